group_name: arm_with_torso
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.38615
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 1.322058312232647
      - position: -0.2608310927677099
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 1.584024363677011
      - joint_name: elbow_flex_joint
        position: -1.624183695692017
      - joint_name: forearm_roll_joint
        position: -0.2186833502072732
      - position: 0.5254118163348398
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -1.624022168209077