robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
allowed_collision_matrix:
  entry_values:
    - [false, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, false, true, true, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, true, false, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [false, true, false, false, true, true, true, false, false, true, true, false, true, true, true, true, false, false, true, true, true]
    - [true, true, true, true, false, true, false, true, true, false, true, true, true, true, true, true, true, true, true, false, true]
    - [false, false, false, true, true, false, true, false, false, true, true, false, true, false, true, true, false, false, true, true, true]
    - [false, false, false, true, false, true, false, false, false, true, false, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, false, true, false, false, false, true, false, true, true, false, true, true, true, true, true, false, false, false]
    - [true, true, true, false, true, false, false, true, false, false, true, true, false, true, true, true, true, true, false, false, false]
    - [false, false, false, true, false, true, true, false, false, false, true, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, false, true, true, true, true, true, true, true, true, true, true]
    - [true, true, true, false, true, false, false, true, true, false, true, false, true, true, true, true, true, true, true, false, false]
    - [false, false, false, true, true, true, true, false, false, true, true, true, false, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, false, false, true, true, false, true, true, false, false, true, true, true, true, true, false, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, false, true, true, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, true, false, true, true, false, true, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, false, true, false, false, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, false, true, true, false, false, false, false]
    - [true, true, true, true, true, true, true, false, false, true, true, true, true, true, true, false, false, false, false, true, true]
    - [false, false, false, true, false, true, true, false, false, true, true, false, true, false, true, true, false, false, true, false, true]
    - [false, false, false, true, true, true, true, false, false, true, true, false, true, true, true, false, false, false, true, true, false]
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
          position: [0.8014428846374064, 0.1761907157631266, 0.553411134482676]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
          position: [0.8014428846374064, 0.1761907157631266, 0.4734111344826759]
      header:
        frame_id: base_link
      id: base
    - header:
        frame_id: base_link
      id: side_back
      primitive_poses:
        - position: [1.132557045586878, 0.2896077004643925, 0.833411134482676]
          orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
          position: [0.8487449076301881, 0.1923931421490218, 1.183411134482676]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      header:
        frame_id: base_link
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
          position: [0.4703287236879344, 0.06277373106186077, 0.6334111344826758]
      id: side_frontA
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.4703287236879344, 0.06277373106186077, 0.9334111344826759]
          orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
      id: side_frontB
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
          position: [0.9148598693386722, -0.1549234451863453, 0.833411134482676]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - header:
        frame_id: base_link
      id: side_right
      primitive_poses:
        - position: [0.6880258999361404, 0.5073048767125985, 0.833411134482676]
          orientation: [0, 0, 0.1642551980065864, 0.9864178779441384]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box