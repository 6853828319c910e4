max_velocity_scaling_factor: 0
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2059842881130719
        joint_name: torso_lift_joint
      - position: 0.1004105786865074
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.03832503680044864
      - position: 0.2282927608835033
        joint_name: upperarm_roll_joint
      - position: 0.5334667895751064
        joint_name: elbow_flex_joint
      - position: 2.875099943699116
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -1.08382948077166
      - joint_name: wrist_roll_joint
        position: -3.141592653589793
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link