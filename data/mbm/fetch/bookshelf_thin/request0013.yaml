max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.0637047198850354
      - joint_name: shoulder_pan_joint
        position: -0.2273188039510483
      - position: -0.6345211044833049
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 0.7218324956307977
      - position: 1.047386625871183
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.720285566442287
      - joint_name: wrist_flex_joint
        position: -0.7355429743857609
      - joint_name: wrist_roll_joint
        position: -1.209955798584181
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: arm_with_torso