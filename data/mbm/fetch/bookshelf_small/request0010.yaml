max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.1577877798754355
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.3036077440552746
      - position: -0.9504915931501419
        joint_name: shoulder_lift_joint
      - position: 0.6703210773626849
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.082682703651245
      - position: -1.254854795951297
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.04667411289706125
      - joint_name: wrist_roll_joint
        position: 0.8922087190366321
allowed_planning_time: 60
group_name: arm_with_torso
max_velocity_scaling_factor: 0