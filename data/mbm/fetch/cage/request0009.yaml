goal_constraints:
  - joint_constraints:
      - position: 0.01379675386203119
        joint_name: torso_lift_joint
      - position: -0.285329147022689
        joint_name: shoulder_pan_joint
      - position: -0.09095754617308345
        joint_name: shoulder_lift_joint
      - position: 0.7043367606929969
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.4590652555383375
      - position: -0.7842153347306835
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 1.998915823650313
      - position: -0.3206257971774846
        joint_name: wrist_roll_joint
group_name: arm_with_torso
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60