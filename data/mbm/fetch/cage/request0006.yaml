workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.1251360679770403
      - position: 0.2364927164595458
        joint_name: shoulder_lift_joint
      - position: 3.136327322584098
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.502356870680599
      - joint_name: forearm_roll_joint
        position: -3.126625181341103
      - position: 1.831976700909915
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -0.004891570243005661
num_planning_attempts: 2