workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, 0, 0, 0.05, 0, 0, 0.4389152744659949, 0.5398354538259352, -0.5048884605178826, 1.021022617850002, -2.462205334824573, 1.325477014027857, -2.783570096204568, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3456513223750936
      - joint_name: shoulder_pan_joint
        position: 0.360788408311183
      - joint_name: shoulder_lift_joint
        position: 0.3611071930668837
      - position: -0.6040120750713401
        joint_name: upperarm_roll_joint
      - position: 1.002418071343312
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -2.571138533320927
      - position: 1.1408030190459
        joint_name: wrist_flex_joint
      - position: -2.750161466452045
        joint_name: wrist_roll_joint
group_name: arm_with_torso