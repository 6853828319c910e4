group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
allowed_planning_time: 60
planner_id: BKPIECE_BOOKSHELF_SMALL
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.38615
      - position: 0.7680606291990406
        joint_name: shoulder_pan_joint
      - position: -0.6952478987352018
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 2.110954931452598
      - joint_name: elbow_flex_joint
        position: -0.8752764391842457
      - joint_name: forearm_roll_joint
        position: -3.141592621140632
      - joint_name: wrist_flex_joint
        position: 0.1363913041641567
      - position: 0.7287084895777006
        joint_name: wrist_roll_joint
num_planning_attempts: 2
max_velocity_scaling_factor: 0