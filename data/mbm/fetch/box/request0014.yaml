allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
group_name: arm_with_torso
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3812555447580128
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.3228924099079913
      - joint_name: shoulder_lift_joint
        position: 0.05583103923436732
      - joint_name: upperarm_roll_joint
        position: -3.137335663154051
      - joint_name: elbow_flex_joint
        position: -0.4069362641342884
      - position: -0.01404362044304705
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -1.106396783015689
      - joint_name: wrist_roll_joint
        position: 3.133533577705519
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]