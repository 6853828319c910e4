goal_constraints:
  - joint_constraints:
      - position: 0.01769413467109433
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 1.605585976334603
      - position: -0.7209768486375863
        joint_name: shoulder_lift_joint
      - position: 2.0253349337017
        joint_name: upperarm_roll_joint
      - position: -2.060359730174734
        joint_name: elbow_flex_joint
      - position: -0.3057357432347451
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 1.24173209076456
      - joint_name: wrist_roll_joint
        position: -2.258099793950006
group_name: arm_with_torso
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.2032133788878755, 0.05, 0, 0, 1.602939942264636, 1.155137780796162, 1.983600648718589, -0.7570112737692963, -1.708379809895182, -1.20567920156885, 0.5929945077158716, 0.05, 0.05]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood