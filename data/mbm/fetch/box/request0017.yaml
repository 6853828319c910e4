max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.2600200466394784
      - joint_name: shoulder_pan_joint
        position: -0.9849425712390438
      - joint_name: shoulder_lift_joint
        position: -0.006412177520025516
      - joint_name: upperarm_roll_joint
        position: 0.2523936248958659
      - joint_name: elbow_flex_joint
        position: 0.5537159756425145
      - joint_name: forearm_roll_joint
        position: -0.2900830434872679
      - joint_name: wrist_flex_joint
        position: 1.039948119152803
      - position: 0.2802500643623028
        joint_name: wrist_roll_joint
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: arm_with_torso
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link