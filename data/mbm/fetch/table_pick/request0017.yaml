planner_id: BKPIECEGood
group_name: arm_with_torso
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 0.3251807810828702
        joint_name: torso_lift_joint
      - position: -0.7727880582240186
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.078303077778285
      - joint_name: upperarm_roll_joint
        position: 0.9298721472749044
      - position: -1.465095052159884
        joint_name: elbow_flex_joint
      - position: -2.183480374424755
        joint_name: forearm_roll_joint
      - position: -0.7350875934815192
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 1.857889810995009
allowed_planning_time: 60
max_acceleration_scaling_factor: 0