group_name: arm_with_torso
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1915216574927442
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -1.498831519171931
      - position: -0.2560160777431725
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -0.1730802369042958
      - position: 0.8612412718004632
        joint_name: elbow_flex_joint
      - position: -2.947634483988708
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.9749653030736548
      - joint_name: wrist_roll_joint
        position: 2.802425926077918
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0