workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 9.534866408572472e-05
      - joint_name: shoulder_pan_joint
        position: 0.7963384324722192
      - joint_name: shoulder_lift_joint
        position: -0.1402975254110037
      - joint_name: upperarm_roll_joint
        position: 1.632407460562802
      - joint_name: elbow_flex_joint
        position: -1.194633123110403
      - position: -0.1493910070461753
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.1045060268051927
      - joint_name: wrist_roll_joint
        position: -1.571510562525571
planner_id: BKPIECE_BOOKSHELF_SMALL
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2