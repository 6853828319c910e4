num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.03719415736524479
      - joint_name: shoulder_pan_joint
        position: -0.338506429904963
      - position: 0.1989704806829835
        joint_name: shoulder_lift_joint
      - position: 2.87861567792548
        joint_name: upperarm_roll_joint
      - position: 0.4640278178179272
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.2665422705516031
      - position: -1.812317736191195
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -3.141592653589793
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]