start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: arm_with_torso
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.38615
        joint_name: torso_lift_joint
      - position: -0.702554611159545
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.2239756666163997
      - joint_name: upperarm_roll_joint
        position: -1.597630138053295
      - position: -1.444570609390726
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: 0.2271400227818369
      - joint_name: wrist_flex_joint
        position: 1.273405245612577
      - position: 1.564022809616346
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60