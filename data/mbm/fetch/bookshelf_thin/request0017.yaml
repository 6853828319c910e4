allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.38615
      - joint_name: shoulder_pan_joint
        position: 1.176594560068998
      - joint_name: shoulder_lift_joint
        position: -0.6737370046079658
      - position: 2.506608038695583
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: -0.4453707948612315
      - joint_name: forearm_roll_joint
        position: 0.4295869400445959
      - joint_name: wrist_flex_joint
        position: -0.292569586761257
      - position: -3.061931138653962
        joint_name: wrist_roll_joint
max_velocity_scaling_factor: 0
group_name: arm_with_torso