allowed_planning_time: 60
planner_id: BKPIECE_BOOKSHELF_SMALL
goal_constraints:
  - joint_constraints:
      - position: 6.57539517803427e-07
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.1794414153546995
      - joint_name: shoulder_lift_joint
        position: -1.220922900911028
      - joint_name: upperarm_roll_joint
        position: 1.108831774813635
      - position: 1.368594440482624
        joint_name: elbow_flex_joint
      - position: -1.784831048768646
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.4088183921503551
      - joint_name: wrist_roll_joint
        position: 1.45735257820411
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: arm_with_torso
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
max_velocity_scaling_factor: 0