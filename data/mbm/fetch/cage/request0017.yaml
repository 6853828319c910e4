workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.2227375047357792
      - position: 0.1570630236868621
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.3902881877283902
      - position: 3.13934957443242
        joint_name: upperarm_roll_joint
      - position: 0.6683778580217189
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.005781141437083612
      - position: -1.854219372880807
        joint_name: wrist_flex_joint
      - position: 3.131997435132316
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60