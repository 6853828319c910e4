group_name: arm_with_torso
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
goal_constraints:
  - joint_constraints:
      - position: 1.796406250590404e-08
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.2101594498753411
      - position: 0.3676860767136519
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 2.494200983680566
      - position: 1.06583738294144
        joint_name: elbow_flex_joint
      - position: -2.438323045738795
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 2.071794049968959
      - joint_name: wrist_roll_joint
        position: 0.3038884113736763
planner_id: BKPIECEGood