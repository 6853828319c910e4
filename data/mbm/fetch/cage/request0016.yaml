group_name: arm_with_torso
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.06385450212355481
        joint_name: torso_lift_joint
      - position: 0.282534547709035
        joint_name: shoulder_pan_joint
      - position: -0.005282637858853849
        joint_name: shoulder_lift_joint
      - position: 2.751301530269715
        joint_name: upperarm_roll_joint
      - position: 0.1913947695740705
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -2.737259897159598
      - joint_name: wrist_flex_joint
        position: 1.743150149677855
      - joint_name: wrist_roll_joint
        position: 0.06640309539410764
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
allowed_planning_time: 60
max_acceleration_scaling_factor: 0