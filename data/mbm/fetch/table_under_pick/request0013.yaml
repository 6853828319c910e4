num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.3276654749534147, 0.05, 0, 0, 0.4145901173635611, 1.279980099076821, -0.364336430584465, -0.1812371208064963, -2.991586057805576, 1.105669665601833, -3.106729120810082, 0.05, 0.05]
planner_id: BKPIECEGood
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3861411677647569
        joint_name: torso_lift_joint
      - position: 0.1882696900644899
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.431120637559252
      - position: -0.4460221356702093
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -1.72905035697705
      - joint_name: forearm_roll_joint
        position: -3.133469679566062
      - joint_name: wrist_flex_joint
        position: -0.283435944925494
      - position: -3.09086656278853
        joint_name: wrist_roll_joint