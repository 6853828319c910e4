allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3861286773893496
      - joint_name: shoulder_pan_joint
        position: -0.01814449571566697
      - joint_name: shoulder_lift_joint
        position: 0.9828548099427602
      - joint_name: upperarm_roll_joint
        position: 1.946470226833965
      - position: 1.147719003448245
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 1.035380001442319
      - joint_name: wrist_flex_joint
        position: 0.181266636021055
      - position: 2.666546650722309
        joint_name: wrist_roll_joint
planner_id: BKPIECE_BOOKSHELF_SMALL
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
group_name: arm_with_torso
max_velocity_scaling_factor: 0