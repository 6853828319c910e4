start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
allowed_planning_time: 60
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.005350505875983058
      - position: 0.197678049811149
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1174996039426573
      - position: 2.094777560174034
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.7096659266644201
      - joint_name: forearm_roll_joint
        position: 1.08997457555112
      - joint_name: wrist_flex_joint
        position: -1.810748056507855
      - joint_name: wrist_roll_joint
        position: -2.750544025754041
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood