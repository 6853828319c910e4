num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: arm_with_torso
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
goal_constraints:
  - joint_constraints:
      - position: 0.3852383629230854
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -1.602649090030858
      - joint_name: shoulder_lift_joint
        position: 0.555345917372314
      - joint_name: upperarm_roll_joint
        position: 0.7804958779517394
      - joint_name: elbow_flex_joint
        position: 0.9251487384976463
      - position: 2.374907011533166
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 1.135362580432236
      - position: 2.651493490764368
        joint_name: wrist_roll_joint