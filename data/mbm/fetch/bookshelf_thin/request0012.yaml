num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - position: 0.3829163971077189
        joint_name: torso_lift_joint
      - position: -0.2680181345343026
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.3061821731203885
      - position: 1.094477253996061
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.8086295057224079
      - position: -0.3760059231901903
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.1344585463133146
      - position: -0.6468487775528052
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0