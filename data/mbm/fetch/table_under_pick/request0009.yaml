num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 0.377304957068788
        joint_name: torso_lift_joint
      - position: 0.1190108025225752
        joint_name: shoulder_pan_joint
      - position: -0.1987843081634865
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -0.04142239607893018
      - position: 1.811794889591676
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 2.904867216871014
      - position: 1.622242758245114
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -3.114675368077433
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.3265379907622198, 0.05, 0, 0, 0.01939761877369174, 1.175314058023173, 1.174651574351558, 0.1272705270992541, 1.657836325647234, 1.20337528941571, -3.141592653589793, 0.05, 0.05]
    header:
      frame_id: base_link
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]