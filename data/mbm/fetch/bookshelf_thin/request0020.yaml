max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.1016656426898307
        joint_name: torso_lift_joint
      - position: 0.0413146022320893
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.1108414992001549
      - position: -1.726128197077119
        joint_name: upperarm_roll_joint
      - position: 0.9000798975364033
        joint_name: elbow_flex_joint
      - position: 1.849105509301524
        joint_name: forearm_roll_joint
      - position: 0.1960016479297475
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -0.2651834141979378
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: arm_with_torso
max_velocity_scaling_factor: 0
num_planning_attempts: 2