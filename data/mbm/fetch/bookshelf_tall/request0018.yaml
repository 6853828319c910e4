max_velocity_scaling_factor: 0
planner_id: BKPIECE_BOOKSHELF_SMALL
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3726519467019268
      - position: -0.6541917883358257
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9943772284585843
      - position: -0.3956438563162126
        joint_name: upperarm_roll_joint
      - position: 1.123272214364306
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.7227815845900596
      - position: -0.1075055231696437
        joint_name: wrist_flex_joint
      - position: -0.5024167159685694
        joint_name: wrist_roll_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: arm_with_torso