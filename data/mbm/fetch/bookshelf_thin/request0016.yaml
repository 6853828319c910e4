group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.1388643578071184
      - position: -0.6426073546675173
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.4961908573404205
      - position: -1.027151172690913
        joint_name: upperarm_roll_joint
      - position: -0.716671719715063
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 3.141592653589793
      - position: 0.09943611883830938
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -2.288159342753206
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood