workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: arm_with_torso
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0.05, 0, 0, 0.4878497191324498, 0.6284058579241425, 0.8158818634763583, 1.486185225495395, 2.13191222974556, 1.236561056635483, 2.260668890236015, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3600324766522622
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.6382486771526641
      - joint_name: shoulder_lift_joint
        position: 0.4815935562263983
      - position: 1.019353838458956
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 1.401862454281514
      - joint_name: forearm_roll_joint
        position: 2.325961588660968
      - joint_name: wrist_flex_joint
        position: 1.076173742227042
      - position: 2.22329816533083
        joint_name: wrist_roll_joint