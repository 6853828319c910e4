group_name: arm_with_torso
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.1080377574387554
      - joint_name: shoulder_pan_joint
        position: 0.2241754035724227
      - joint_name: shoulder_lift_joint
        position: 0.1326165278000725
      - position: 2.118545565644205
        joint_name: upperarm_roll_joint
      - position: 0.8838173106513264
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 1.104688245606028
      - position: -1.885638348247676
        joint_name: wrist_flex_joint
      - position: -2.4951823603533
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]