num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: arm_with_torso
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3860961386728891
      - position: 0.9749524968538996
        joint_name: shoulder_pan_joint
      - position: 1.04624905713031
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 3.015254129944981
      - position: 1.176054222173894
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -1.903362157869102
      - joint_name: wrist_flex_joint
        position: 0.3341984560047173
      - joint_name: wrist_roll_joint
        position: -1.164285487352086