group_name: arm_with_torso
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.3852411771716904
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.8263810033521566
      - position: 0.9456999754708154
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 1.944003960052428
      - position: -1.339107308547835
        joint_name: elbow_flex_joint
      - position: -1.784557631571617
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.8084192908680976
      - joint_name: wrist_roll_joint
        position: 0.9930601275111298
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1421645228592454, 0.05, 0, 0, 0.5961516803041852, 1.150253836169716, 2.110565397898475, -0.6646718203056375, -1.528072212657009, -1.16147611577867, 0.3938599932070801, 0.05, 0.05]
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2