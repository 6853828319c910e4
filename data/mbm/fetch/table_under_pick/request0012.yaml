goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3859569458497646
      - position: -0.09346415715505739
        joint_name: shoulder_pan_joint
      - position: 1.244052259976303
        joint_name: shoulder_lift_joint
      - position: 2.532675209497026
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.551358822532666
      - joint_name: forearm_roll_joint
        position: -0.7528609934808451
      - position: -0.4041675745035597
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -2.238019305519681
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
group_name: arm_with_torso
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1184591887192202, 0.05, 0, 0, -0.01557512856643667, 1.474594931909718, 2.805063970707046, 1.286048658243685, -2.632261444746232, -0.2191639027615787, -0.4665354010150774, 0.05, 0.05]
allowed_planning_time: 60