allowed_planning_time: 60
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.119118337748859
      - position: -1.6056
        joint_name: shoulder_pan_joint
      - position: -0.8745120972749064
        joint_name: shoulder_lift_joint
      - position: -0.1156365342343442
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 2.161756152023725
      - position: -0.2773402367480213
        joint_name: forearm_roll_joint
      - position: -1.314786196035705
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 0.149934439094351
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]