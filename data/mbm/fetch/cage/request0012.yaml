goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.2276086059714324
      - position: -0.4506683641472028
        joint_name: shoulder_pan_joint
      - position: 0.1880311549176672
        joint_name: shoulder_lift_joint
      - position: -3.141592338552647
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.3317734974002377
      - position: -3.132045143025932
        joint_name: forearm_roll_joint
      - position: 1.045370314247382
        joint_name: wrist_flex_joint
      - position: -0.1424483765941265
        joint_name: wrist_roll_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
max_acceleration_scaling_factor: 0
group_name: arm_with_torso