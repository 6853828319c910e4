num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.0009613485039519589
      - joint_name: shoulder_pan_joint
        position: 0.3727291048153209
      - position: -0.3413030690379151
        joint_name: shoulder_lift_joint
      - position: 1.697709228707839
        joint_name: upperarm_roll_joint
      - position: -1.424025624923373
        joint_name: elbow_flex_joint
      - position: 2.885107203303589
        joint_name: forearm_roll_joint
      - position: -0.6603657042584992
        joint_name: wrist_flex_joint
      - position: 1.439233708492082
        joint_name: wrist_roll_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
planner_id: BKPIECEGood