num_planning_attempts: 2
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 0.3585190325379111
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.7570929705309258
      - joint_name: shoulder_lift_joint
        position: 0.4888144540985719
      - joint_name: upperarm_roll_joint
        position: 1.088158061795847
      - joint_name: elbow_flex_joint
        position: 1.410753106984957
      - position: 2.44046412394306
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 1.177716915386134
      - position: 2.115343692717162
        joint_name: wrist_roll_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0, 0.05, 0, 0, -0.9212076073797493, 0.6279912958502684, 0.8725188792921983, 1.505543935833288, 2.238446830429646, 1.320746366881524, 2.186200641178881, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]