workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3824064883461214
      - position: -0.3020805126655183
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1317349623639932
      - position: 1.016938968124881
        joint_name: upperarm_roll_joint
      - position: 1.026267133251997
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -1.3884799284139
      - joint_name: wrist_flex_joint
        position: 1.029990247760671
      - joint_name: wrist_roll_joint
        position: 0.6471077655142058
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60