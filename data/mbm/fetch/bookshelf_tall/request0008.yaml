planner_id: BKPIECE_BOOKSHELF_SMALL
num_planning_attempts: 2
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
group_name: arm_with_torso
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2863737998416658
        joint_name: torso_lift_joint
      - position: 0.2687600112765645
        joint_name: shoulder_pan_joint
      - position: -1.098957020781929
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -2.800082932593869
      - position: -0.9946439183172411
        joint_name: elbow_flex_joint
      - position: 3.138551255449548
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.1206560242972874
      - joint_name: wrist_roll_joint
        position: -0.1578119027568286
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0