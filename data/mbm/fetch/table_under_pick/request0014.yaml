group_name: arm_with_torso
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0.05, 0, 0, -0.6685938886885658, 1.370692527779511, -0.2971261696449953, -1.122758475726819, -3.098823228623127, 0.2570888880342413, -3.124465266075061, 0.05, 0.05]
    header:
      frame_id: base_link
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3644359833111508
      - joint_name: shoulder_pan_joint
        position: -0.5629677221680397
      - joint_name: shoulder_lift_joint
        position: 1.230588584645976
      - joint_name: upperarm_roll_joint
        position: -0.1890845105003542
      - joint_name: elbow_flex_joint
        position: -1.130459831048158
      - joint_name: forearm_roll_joint
        position: -3.078212078330775
      - position: 0.1059986046793268
        joint_name: wrist_flex_joint
      - position: -3.141592643320022
        joint_name: wrist_roll_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]