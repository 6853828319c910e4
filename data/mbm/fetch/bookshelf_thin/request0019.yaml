group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.3819224766313598
        joint_name: torso_lift_joint
      - position: 1.133182319980105
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.5179259249831845
      - position: -2.748713991049126
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.5541230228364235
      - position: -2.165858852845862
        joint_name: forearm_roll_joint
      - position: 0.04112013727745612
        joint_name: wrist_flex_joint
      - position: -1.31277766121799
        joint_name: wrist_roll_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
allowed_planning_time: 60