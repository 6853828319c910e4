workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECE_BOOKSHELF_SMALL
group_name: arm_with_torso
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.6276695919338727
      - position: -0.2399162550234089
        joint_name: shoulder_lift_joint
      - position: -1.38618007211622
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.348054740972606
      - joint_name: forearm_roll_joint
        position: 0.1165296664994031
      - position: -0.2913414440857297
        joint_name: wrist_flex_joint
      - position: 1.15605524350588
        joint_name: wrist_roll_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0