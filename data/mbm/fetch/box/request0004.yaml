workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: arm_with_torso
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3181357039809601
      - position: -1.527086069831548
        joint_name: shoulder_pan_joint
      - position: -0.006392370660152665
        joint_name: shoulder_lift_joint
      - position: 0.008302152773624212
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.3980151529054847
      - position: -3.141592644388122
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -1.172230056747852
      - position: 3.010008133307393
        joint_name: wrist_roll_joint
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
planner_id: BKPIECEGood