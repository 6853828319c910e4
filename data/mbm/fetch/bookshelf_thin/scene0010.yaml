robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [1.078012647847016, 0.3995604952405108, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Can10
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.779107656705356, 0.4324289952166261, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitive_poses:
        - position: [0.7793974376019973, 0.4395014776122874, 0.44]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [1.048151616049809, -0.3292371037381118, 0.6899999999999999]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.753278227837971, -0.1979720528576644, 0.6899999999999999]
    - header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.07391235726135, 0.2994875321144498, 0.9399999999999999]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.7696920095329852, 0.2026277914720369, 0.9399999999999999]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.05034286679704, -0.275756758712274, 1.19]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.7521738244346224, -0.2249264646854426, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.066341692998707, 0.1147155532103719, 1.44]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
    - primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [1.242949882127211, -0.4602878172774519, 0.82]
      header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [1.283888543546036, 0.5388738443175248, 0.82]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.6434528851702253, -0.4357246204261572, 0.82]
      header:
        frame_id: base_link
      id: leg_fl
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.6843915465890498, 0.5634370411688195, 0.82]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9636707143581305, 0.0515746119456838, 0.35]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      id: shelf_bottom
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.9636707143581305, 0.0515746119456838, 0.85]
    - primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.9636707143581305, 0.0515746119456838, 0.6]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9636707143581305, 0.0515746119456838, 1.1]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9636707143581305, 0.0515746119456838, 1.35]
          orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.9636707143581305, 0.0515746119456838, 1.6]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02047362211509294, 0.9997903934312874]
          position: [0.9636707143581305, 0.0515746119456838, 0.9]
      id: shelf_vert
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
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
name: ""