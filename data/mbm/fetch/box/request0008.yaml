start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.3855727227945425
        joint_name: torso_lift_joint
      - position: 0.5124747773310563
        joint_name: shoulder_pan_joint
      - position: -0.1135880533944514
        joint_name: shoulder_lift_joint
      - position: 3.127982663741249
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.7456674046655273
      - position: 0.01458693773239005
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.9482406506097677
      - position: 3.141592653589793
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0