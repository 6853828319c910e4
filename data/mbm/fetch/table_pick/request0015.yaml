allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_velocity_scaling_factor: 0
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2524504986649404
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.1095385222587
      - joint_name: shoulder_lift_joint
        position: 1.275635696767311
      - position: 0.9671505838404231
        joint_name: upperarm_roll_joint
      - position: -1.813391635748109
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -2.236635313816747
      - joint_name: wrist_flex_joint
        position: -0.8205323340987
      - position: 2.13109391668276
        joint_name: wrist_roll_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]