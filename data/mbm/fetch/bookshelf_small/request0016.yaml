max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
group_name: arm_with_torso
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.2221359113906598
        joint_name: torso_lift_joint
      - position: -0.05219867316237285
        joint_name: shoulder_pan_joint
      - position: -0.1277908067334923
        joint_name: shoulder_lift_joint
      - position: -1.418235402762666
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.9174705351719881
      - position: 0.2382289430072913
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.07678922042747167
      - position: 1.130867015580286
        joint_name: wrist_roll_joint