goal_constraints:
  - joint_constraints:
      - position: 0.3595842582725318
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 1.028256268108684
      - joint_name: shoulder_lift_joint
        position: 1.238168226816905
      - joint_name: upperarm_roll_joint
        position: 0.09735590066519151
      - joint_name: elbow_flex_joint
        position: -1.29506295040205
      - position: -0.800867588179802
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.07712599867189723
      - joint_name: wrist_roll_joint
        position: 0.7643086198899969
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECE_BOOKSHELF_SMALL
num_planning_attempts: 2
group_name: arm_with_torso