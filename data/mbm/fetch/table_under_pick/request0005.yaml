goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3200641143599118
      - position: 0.390844047336702
        joint_name: shoulder_pan_joint
      - position: 1.501202250397725
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 3.141568875257432
      - joint_name: elbow_flex_joint
        position: 1.939845131136388
      - position: 2.992094729930113
        joint_name: forearm_roll_joint
      - position: 0.4451262074671599
        joint_name: wrist_flex_joint
      - position: 0.1343930024701487
        joint_name: wrist_roll_joint
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.0008955108794550318, 0.05, 0, 0, 1.603359640591895, 1.517999960538241, -1.519578520299729, 1.668092795395614, -1.869299541490906, 0.360766835323327, -1.310001268836738, 0.05, 0.05]
    header:
      frame_id: base_link
planner_id: BKPIECEGood
group_name: arm_with_torso