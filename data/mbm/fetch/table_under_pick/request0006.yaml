max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.3813898419970458
        joint_name: torso_lift_joint
      - position: -1.24272209748566
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.9722801209423453
      - joint_name: upperarm_roll_joint
        position: -0.4979108490438663
      - position: -0.8310027541098076
        joint_name: elbow_flex_joint
      - position: -1.933322823229504
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.3136550464099599
      - joint_name: wrist_roll_joint
        position: 2.234021609140777
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.0001101314102025378, 0.05, 0, 0, -1.532667180150614, 1.402173860427052, -0.6434799000567344, -1.280002094234955, -2.092371218630346, 0.2641910902897552, 2.211125298371179, 0.05, 0.05]
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
allowed_planning_time: 60