group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 0.0234167118621858
        joint_name: torso_lift_joint
      - position: 0.6149902824081599
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.139508656445329
      - joint_name: upperarm_roll_joint
        position: -0.4231575009671689
      - position: 1.178313507171433
        joint_name: elbow_flex_joint
      - position: 0.6193311723100167
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.00314169732414416
      - position: -0.4454465917329793
        joint_name: wrist_roll_joint
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECE_BOOKSHELF_SMALL
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]