max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3861491242794308
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -1.383209980621092
      - joint_name: shoulder_lift_joint
        position: -0.1269537534339518
      - joint_name: upperarm_roll_joint
        position: -3.131485915877465
      - joint_name: elbow_flex_joint
        position: -1.362116905283277
      - joint_name: forearm_roll_joint
        position: -0.02865205693608391
      - joint_name: wrist_flex_joint
        position: 1.236692230437761
      - joint_name: wrist_roll_joint
        position: 3.141592653589793
group_name: arm_with_torso
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]