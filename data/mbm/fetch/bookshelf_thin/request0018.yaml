group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0
      - joint_name: shoulder_pan_joint
        position: -1.28319503494745
      - position: 0.1386915925617786
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -1.373732194728709
      - joint_name: elbow_flex_joint
        position: -0.6821242920872067
      - joint_name: forearm_roll_joint
        position: -3.141592653589793
      - joint_name: wrist_flex_joint
        position: -0.0480569049625913
      - position: -1.810202841534424
        joint_name: wrist_roll_joint
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]