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
    - id: Can1
      primitive_poses:
        - position: [0.6144775446820296, -0.7573857446915767, 1.38]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
          position: [0.718656126665508, -0.4688747795603972, 1.38]
    - primitive_poses:
        - position: [0.5856041929175031, -0.3143229526554674, 1.38]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.2571075195643329, -0.9591851651626185, 0.78]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can5
      primitive_poses:
        - orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
          position: [0.3207161185125276, -0.6935832256620693, 0.78]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
          position: [0.6194327219111089, -0.2952206859109378, 0.78]
      header:
        frame_id: base_link
    - id: Can7
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4673393584290324, -0.8404716182346533, 1.08]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
          position: [0.6871120458660043, -0.4866870659225092, 1.08]
      header:
        frame_id: base_link
      id: Can8
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4460922290797869, -0.3931024570136071, 1.08]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5554187307719417, -0.9055767718944625, 0.7]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
    - primitive_poses:
        - position: [0.5554187307719417, -0.9055767718944625, 1]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.5554187307719417, -0.9055767718944625, 1.3]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5554187307719417, -0.9055767718944625, 1.6]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
    - primitive_poses:
        - position: [0.1200369736092466, -1.151427794934685, 0.82]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.9908004879346368, -0.65972574885424, 0.82]
          orientation: [0, 0, -0.5041319043264149, 0.8636266687870532]
      header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link