group_name: arm_with_torso
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1472670027306533, 0.05, 0, 0, -0.6238109250862997, 1.241315090769787, 1.314800116655817, -1.024859034948884, -1.562863830212128, -0.922937608108751, 1.010686499534523, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - position: 0.3861415700272056
        joint_name: torso_lift_joint
      - position: -0.7019068851080497
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.074409084347889
      - position: 1.038891038172284
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -1.396345392001289
      - joint_name: forearm_roll_joint
        position: -2.080845989337886
      - joint_name: wrist_flex_joint
        position: -0.7976122102375035
      - joint_name: wrist_roll_joint
        position: 1.6910136219525
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""