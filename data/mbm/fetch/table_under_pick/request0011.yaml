group_name: arm_with_torso
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1591572365306198, 0.05, 0, 0, 0.4411689811426088, 1.289997960131733, 3.141592653589793, 0.05021210436376869, 0.1873914866355683, 1.246284125829564, 3.081373636094925, 0.05, 0.05]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.36338891006086
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.07847830470778493
      - joint_name: shoulder_lift_joint
        position: 1.494087557143483
      - joint_name: upperarm_roll_joint
        position: 2.822898158254886
      - joint_name: elbow_flex_joint
        position: 1.276799365731224
      - position: -2.601377870672011
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.2535288186247579
      - position: -0.5035500169172474
        joint_name: wrist_roll_joint
num_planning_attempts: 2