max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: arm_with_torso
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
planner_id: BKPIECE_BOOKSHELF_SMALL
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.38615
      - joint_name: shoulder_pan_joint
        position: -0.6990160213903606
      - position: -0.8009197489902835
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -1.51356591541548
      - position: -1.612527387880116
        joint_name: elbow_flex_joint
      - position: 0.8023136022256032
        joint_name: forearm_roll_joint
      - position: 0.959661509348312
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 1.558981442221102
num_planning_attempts: 2
allowed_planning_time: 60