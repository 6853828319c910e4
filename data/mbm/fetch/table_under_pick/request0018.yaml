goal_constraints:
  - joint_constraints:
      - position: 0.385621473738743
        joint_name: torso_lift_joint
      - position: 1.510994485151655
        joint_name: shoulder_pan_joint
      - position: 1.110586510278569
        joint_name: shoulder_lift_joint
      - position: 3.04772825961577
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.9721749916230945
      - joint_name: forearm_roll_joint
        position: 0.5439449455246552
      - joint_name: wrist_flex_joint
        position: 0.1605382664916195
      - position: 2.647778222697688
        joint_name: wrist_roll_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.04769719766080134, 0.05, 0, 0, 1.516568640476249, 1.51228619181545, 2.996492348124865, 1.210710523615034, 0.4768135627407581, 0.3350999825238379, 2.696182025993964, 0.05, 0.05]
allowed_planning_time: 60
num_planning_attempts: 2
group_name: arm_with_torso
max_acceleration_scaling_factor: 0