max_velocity_scaling_factor: 0
group_name: arm_with_torso
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.307258203503206
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -1.093475685025207
      - joint_name: shoulder_lift_joint
        position: 0.06897613758244368
      - position: -2.983966410980985
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.3749472752871094
      - joint_name: forearm_roll_joint
        position: -0.1761075094690352
      - position: -1.12586305707402
        joint_name: wrist_flex_joint
      - position: 2.97254558772065
        joint_name: wrist_roll_joint
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]