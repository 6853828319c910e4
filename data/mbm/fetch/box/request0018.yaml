goal_constraints:
  - joint_constraints:
      - position: 0.3852101071279533
        joint_name: torso_lift_joint
      - position: -1.104705719492209
        joint_name: shoulder_pan_joint
      - position: 0.06859865481955979
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 0.2335283087973219
      - position: 0.5909051163264776
        joint_name: elbow_flex_joint
      - position: -0.2951746303557528
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.9235073443131899
      - position: 0.2635351390083761
        joint_name: wrist_roll_joint
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
planner_id: BKPIECEGood
num_planning_attempts: 2