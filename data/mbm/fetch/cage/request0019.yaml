workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
planner_id: BKPIECEGood
group_name: arm_with_torso
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 5.033864747174308e-05
      - position: 0.1978457017667517
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.2837695237932209
      - joint_name: upperarm_roll_joint
        position: 2.903107917720993
      - joint_name: elbow_flex_joint
        position: 0.7450056204601666
      - joint_name: forearm_roll_joint
        position: 0.2628285411675583
      - joint_name: wrist_flex_joint
        position: -2.020362430035252
      - position: -3.141592653589793
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0
num_planning_attempts: 2