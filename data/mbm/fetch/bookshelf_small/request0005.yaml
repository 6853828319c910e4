allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3860596395207616
      - joint_name: shoulder_pan_joint
        position: -1.435041712092676
      - joint_name: shoulder_lift_joint
        position: 0.2481421764600035
      - joint_name: upperarm_roll_joint
        position: -1.662133349632638
      - position: -1.021988332477112
        joint_name: elbow_flex_joint
      - position: 1.811086876220648
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.2286002446371038
      - position: -0.3927307986721869
        joint_name: wrist_roll_joint
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: arm_with_torso