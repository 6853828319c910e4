max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2686834726658855
        joint_name: torso_lift_joint
      - position: -0.1006076554012651
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9295667561109301
      - position: -3.141592653589793
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.9352320259923976
      - joint_name: forearm_roll_joint
        position: -1.56205258401794
      - joint_name: wrist_flex_joint
        position: 0.6670923494999659
      - position: -1.572659871703107
        joint_name: wrist_roll_joint
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]