start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0
      - position: 0.5084493629692772
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.1380222343397077
      - joint_name: upperarm_roll_joint
        position: 1.708304387888154
      - position: -1.945192142697568
        joint_name: elbow_flex_joint
      - position: 3.141592653589793
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -1.141891560495516
      - position: 1.375860409387825
        joint_name: wrist_roll_joint
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0