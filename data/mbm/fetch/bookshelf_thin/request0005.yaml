group_name: arm_with_torso
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 7.496851084211809e-07
      - joint_name: shoulder_pan_joint
        position: 1.210248576911368
      - joint_name: shoulder_lift_joint
        position: -0.8275248595475706
      - joint_name: upperarm_roll_joint
        position: -3.127326941842165
      - position: -1.001287105442372
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -2.15736217550004
      - joint_name: wrist_flex_joint
        position: -0.3036712344129886
      - joint_name: wrist_roll_joint
        position: -0.9761341939518802
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0