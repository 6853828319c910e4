allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 5.677976250457978e-07
      - position: 0.08309456805826246
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.009813984660145271
      - position: -2.163578467964859
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.066393187674853
      - position: -1.268311571106725
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -2.097352718957604
      - position: 2.480212628880796
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
planner_id: BKPIECEGood