allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3860083561946153
        joint_name: torso_lift_joint
      - position: 0.1833799646076034
        joint_name: shoulder_pan_joint
      - position: 1.154775026609528
        joint_name: shoulder_lift_joint
      - position: 2.917981180824297
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.351268413502731
      - position: -0.4558543283667959
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.217901600902396
      - joint_name: wrist_roll_joint
        position: -2.605731884795149
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]