robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
allowed_collision_matrix:
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]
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
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [1.031088071323357, -0.3567461234160859, 0.44]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8050663579024021, -0.1578345166459539, 1.44]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.765163889637967, -0.2117873185535326, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.851669445813253, -0.5993410801121504, 0.6899999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.4756920712259007, -0.6031870578657228, 0.6899999999999999]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can4
    - primitive_poses:
        - position: [0.9925606194847985, -0.4088397423690327, 0.9399999999999999]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
      header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.8682800115269512, -0.07236226692802317, 0.9399999999999999]
      id: Can6
    - id: Can7
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.7578978231765322, -0.7261312763261653, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.5406155100310652, -0.5154029787004776, 1.19]
      header:
        frame_id: base_link
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [1.137984484379737, -0.2122096761958022, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.7450754273093859, -1.079814912195452, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.339700744081525, -0.2758119690082809, 0.82]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.2626736613970833, -0.7230397221321684, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      id: leg_fr
      primitive_poses:
        - position: [0.8572989781692223, 0.08096322105500262, 0.82]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8011872027393041, -0.4994258455702246, 0.35]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_middle
      primitive_poses:
        - position: [0.8011872027393041, -0.4994258455702246, 0.85]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
    - primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.8011872027393041, -0.4994258455702246, 0.6]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8011872027393041, -0.4994258455702246, 1.1]
          orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.8011872027393041, -0.4994258455702246, 1.35]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.8011872027393041, -0.4994258455702246, 1.6]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.3130471664245095, 0.9497375803839635]
          position: [0.8011872027393041, -0.4994258455702246, 0.9]
      header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_model_name: fetch
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]