workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.1671907713630125
      - position: 1.275479955134212
        joint_name: shoulder_pan_joint
      - position: -0.7576881543703723
        joint_name: shoulder_lift_joint
      - position: 0.03083316662921391
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 2.062138415926199
      - joint_name: forearm_roll_joint
        position: 3.00872384353377
      - position: 1.305879706675722
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -3.128195059893729
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: arm_with_torso
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, 0, 0.2859449327041689, 0.05, 0, 0, 1.188334089766272, 0.9906575030754784, 0.09585961180958767, 0.4225403257314997, 2.821189971226101, 1.40645585589222, -3.141592653589793, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link