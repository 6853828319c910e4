fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.821746382598381, -0.8085749379408054, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7694477659411549, -0.4808803724535892, 1.44]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: Can10
      header:
        frame_id: base_link
    - id: Can2
      primitive_poses:
        - position: [0.685925944482453, -0.5380103668152959, 0.44]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: Can3
      primitive_poses:
        - position: [0.2972077568469594, -1.167366068310173, 0.6899999999999999]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.3657689678249266, -0.7570018345762034, 0.6899999999999999]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
    - primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.7932786993748435, -0.828047197449127, 0.9399999999999999]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.5093553243574122, -0.6587869298261314, 0.9399999999999999]
      id: Can6
      header:
        frame_id: base_link
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.3353172981493043, -1.141298654528893, 1.19]
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.1427373656874993, -0.909558303652898, 1.19]
      id: Can8
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.8918957665664249, -0.7605918618945872, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2980446392247003, -1.409105288944507, 0.82]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: leg_bl
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.123427953089106, -0.8445325432383305, 0.82]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - id: leg_fl
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.04069900819900577, -0.9138753006258634, 0.82]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
    - primitive_poses:
        - position: [0.7846843056654004, -0.3493025549196867, 0.82]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.5413644724450503, -0.879203921932097, 0.35]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.5413644724450503, -0.879203921932097, 0.85]
      header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5413644724450503, -0.879203921932097, 0.6]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      header:
        frame_id: base_link
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.5413644724450503, -0.879203921932097, 1.1]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.5413644724450503, -0.879203921932097, 1.35]
          orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.5413644724450503, -0.879203921932097, 1.6]
    - primitive_poses:
        - orientation: [0, 0, -0.4665979287854926, 0.8844695432026409]
          position: [0.5413644724450503, -0.879203921932097, 0.9]
      header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch