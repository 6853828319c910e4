group_name: arm_with_torso
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.08292274218982838
      - position: 0.4178280202091234
        joint_name: shoulder_pan_joint
      - position: 0.1634276585291016
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -2.616612642247305
      - joint_name: elbow_flex_joint
        position: 0.5094342264213335
      - joint_name: forearm_roll_joint
        position: 2.60349599325549
      - joint_name: wrist_flex_joint
        position: 1.844522704319679
      - joint_name: wrist_roll_joint
        position: -0.1830121843929968
num_planning_attempts: 2