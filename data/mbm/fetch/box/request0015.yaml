start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3843499930495491
      - joint_name: shoulder_pan_joint
        position: 0.08518252704822779
      - joint_name: shoulder_lift_joint
        position: -0.1966285534234555
      - position: -0.09679717589381868
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.8818651774617189
      - position: -3.019552386955302
        joint_name: forearm_roll_joint
      - position: -0.8971619965939548
        joint_name: wrist_flex_joint
      - position: -3.141592653589793
        joint_name: wrist_roll_joint
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: arm_with_torso