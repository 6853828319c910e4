start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2276268088017936
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.6150315349318461
      - position: 0.05427533438683969
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -1.647100795401427
      - joint_name: elbow_flex_joint
        position: 0.4986986376669934
      - joint_name: forearm_roll_joint
        position: -3.141592653589793
      - position: -0.157259449542597
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -1.468171627719896
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0