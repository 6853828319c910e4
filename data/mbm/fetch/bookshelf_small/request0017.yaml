num_planning_attempts: 2
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 0.258627534925041
        joint_name: torso_lift_joint
      - position: -0.1669857549326911
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.4853720244801658
      - joint_name: upperarm_roll_joint
        position: 1.618475459821891
      - joint_name: elbow_flex_joint
        position: -1.168791884243723
      - position: 2.384361921382309
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.4929676165258517
      - position: 1.887733535036386
        joint_name: wrist_roll_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
allowed_planning_time: 60
planner_id: BKPIECEGood