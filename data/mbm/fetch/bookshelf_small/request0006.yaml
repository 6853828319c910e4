num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.38615
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.3004889789251906
      - position: -1.083039577840068
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -0.4012747592808816
      - joint_name: elbow_flex_joint
        position: 1.260003002112601
      - joint_name: forearm_roll_joint
        position: -0.9883575265948721
      - position: -0.3455026900044587
        joint_name: wrist_flex_joint
      - position: 1.146903638533272
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: arm_with_torso
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""