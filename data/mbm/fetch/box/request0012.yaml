planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3155126994086197
      - position: -0.2190393563283322
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.04403860160888813
      - position: -0.1121922835437863
        joint_name: upperarm_roll_joint
      - position: 0.5228809790353912
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.1265541672667186
      - joint_name: wrist_flex_joint
        position: 1.08938478465275
      - position: -0.1631490926350289
        joint_name: wrist_roll_joint
num_planning_attempts: 2
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
allowed_planning_time: 60
max_velocity_scaling_factor: 0