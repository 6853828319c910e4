workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.2761078312817847, 0.05, 0, 0, -1.154066016814587, 1.265267395819712, 1.6611215699968, -0.3685862602561789, 1.7359720654805, 1.202441830165118, -2.876128936796808, 0.05, 0.05]
allowed_planning_time: 60
group_name: arm_with_torso
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.3861402615300858
        joint_name: torso_lift_joint
      - position: -0.8267728078070732
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.128048229194108
      - position: 1.370761629940134
        joint_name: upperarm_roll_joint
      - position: -1.504708332177834
        joint_name: elbow_flex_joint
      - position: 1.107881897771968
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.6721004849600423
      - joint_name: wrist_roll_joint
        position: -1.530400481885713