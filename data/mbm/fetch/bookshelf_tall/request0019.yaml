max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3053142507851769
      - position: -0.007321401274449415
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.027434397419965
      - position: 2.266335597271147
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.332118552101679
      - position: 2.310044185424355
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.3403507618743365
      - position: 1.218179835366264
        joint_name: wrist_roll_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECE_BOOKSHELF_SMALL
group_name: arm_with_torso
allowed_planning_time: 60
max_velocity_scaling_factor: 0