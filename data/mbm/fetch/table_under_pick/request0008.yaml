group_name: arm_with_torso
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.383815578429262
      - joint_name: shoulder_pan_joint
        position: 1.347817741170896
      - position: 1.509128462698382
        joint_name: shoulder_lift_joint
      - position: 0.05159780702292868
        joint_name: upperarm_roll_joint
      - position: -1.269488432501663
        joint_name: elbow_flex_joint
      - position: -3.047085562013307
        joint_name: forearm_roll_joint
      - position: 0.2405448534957026
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 3.049451516557768
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1448035720483321, 0.05, 0, 0, 1.185393563206143, 1.253471641764353, -0.2388738992650776, -0.202971653546242, -2.986265430270723, 1.056120707190426, 3.141253607696185, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]