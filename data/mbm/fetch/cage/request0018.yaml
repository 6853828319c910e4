start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 4.704380754213851e-05
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.5299116511699286
      - position: 0.2724284557421321
        joint_name: shoulder_lift_joint
      - position: 2.278773241480637
        joint_name: upperarm_roll_joint
      - position: 1.083194765782308
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -2.203651689072696
      - position: 2.015144201408441
        joint_name: wrist_flex_joint
      - position: 0.5550354583059653
        joint_name: wrist_roll_joint
num_planning_attempts: 2