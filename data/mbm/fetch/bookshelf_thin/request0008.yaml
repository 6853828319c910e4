group_name: arm_with_torso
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
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.2253594864795993
      - joint_name: shoulder_pan_joint
        position: -0.7548707759090072
      - joint_name: shoulder_lift_joint
        position: 0.07299249474134913
      - position: -2.534874482659864
        joint_name: upperarm_roll_joint
      - position: 0.09038660206914421
        joint_name: elbow_flex_joint
      - position: 0.9176809883589667
        joint_name: forearm_roll_joint
      - position: 0.1550273628764493
        joint_name: wrist_flex_joint
      - position: 1.627024624205854
        joint_name: wrist_roll_joint
allowed_planning_time: 60