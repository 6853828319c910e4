goal_constraints:
  - joint_constraints:
      - position: 0.0002329636995811257
        joint_name: torso_lift_joint
      - position: 0.9809689706680105
        joint_name: shoulder_pan_joint
      - position: -0.8343259827398124
        joint_name: shoulder_lift_joint
      - position: 0.9364452479272508
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.683681004414962
      - joint_name: forearm_roll_joint
        position: -2.852528659463502
      - position: 0.7522500608793071
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 2.343189204010179
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
planner_id: BKPIECEGood
group_name: arm_with_torso
num_planning_attempts: 2