allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: arm_with_torso
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3854178996291538
      - position: 0.246639467537049
        joint_name: shoulder_pan_joint
      - position: 1.221456913438143
        joint_name: shoulder_lift_joint
      - position: 0.2466267982355225
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.8771067784922468
      - position: 3.141592653589793
        joint_name: forearm_roll_joint
      - position: 0.3533968865644915
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 3.048660466262274