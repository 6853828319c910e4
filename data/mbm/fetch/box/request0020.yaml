start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.304490776069318
      - position: 0.23333088704329
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1445254014931812
      - position: -1.064797692889778
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.8191856843449093
      - joint_name: forearm_roll_joint
        position: -1.823351373883226
      - joint_name: wrist_flex_joint
        position: -1.112921098159162
      - position: 2.339450287711483
        joint_name: wrist_roll_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2