max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.1918831136079319
      - position: -0.1106424411812922
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.8270248455942437
      - position: 0.8290827138616402
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -1.303865825687025
      - position: -2.569588263162243
        joint_name: forearm_roll_joint
      - position: -0.5287611866525899
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 2.087818794912367
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: arm_with_torso
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]