group_name: arm_with_torso
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.002082955034203545
      - joint_name: shoulder_pan_joint
        position: 0.3833251525301276
      - joint_name: shoulder_lift_joint
        position: -1.131113301548999
      - position: -2.627512789523866
        joint_name: upperarm_roll_joint
      - position: -1.107004328371623
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 3.141592646610964
      - position: 0.07510712463605154
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: -0.2088803565491204
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECE_BOOKSHELF_SMALL