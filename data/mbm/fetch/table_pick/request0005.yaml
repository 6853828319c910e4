allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.1743815740699813
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.9342589475713929
      - joint_name: shoulder_lift_joint
        position: 1.513037851988969
      - position: 0.1555032289394677
        joint_name: upperarm_roll_joint
      - position: -1.937554100266575
        joint_name: elbow_flex_joint
      - position: 0.01025414706337204
        joint_name: forearm_roll_joint
      - position: 0.4253673488144021
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -0.0153641140504761
group_name: arm_with_torso