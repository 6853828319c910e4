num_planning_attempts: 2
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3861467469478835
      - joint_name: shoulder_pan_joint
        position: -0.6963014448225862
      - position: -0.006127555291023937
        joint_name: shoulder_lift_joint
      - position: -1.546962296620944
        joint_name: upperarm_roll_joint
      - position: 1.956954458576545
        joint_name: elbow_flex_joint
      - position: -3.141591478909527
        joint_name: forearm_roll_joint
      - position: 1.369944213000581
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -1.596730891085703
group_name: arm_with_torso