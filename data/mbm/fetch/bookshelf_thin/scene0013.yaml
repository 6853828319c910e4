name: ""
robot_model_name: fetch
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
          position: [1.095765601388207, 0.1310206280910174, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7398537324708293, -0.0009263636849395837, 1.44]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      id: Can10
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7992709125240631, 0.1881951942523733, 0.44]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8636236604433766, -0.6078741746368097, 0.6899999999999999]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      id: Can3
    - id: Can4
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5617492647929159, -0.5678229140204599, 0.6899999999999999]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
    - primitive_poses:
        - position: [1.034330691794146, -0.06452325002230289, 0.9399999999999999]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      header:
        frame_id: base_link
    - id: Can6
      primitive_poses:
        - position: [0.8045147444985016, 0.2048860178774387, 0.9399999999999999]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
          position: [0.9186823359768551, -0.4326254925969131, 1.19]
      id: Can7
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
          position: [0.6577432192242416, -0.2622795308045199, 1.19]
    - primitive_poses:
        - position: [1.057748103142369, 0.01001305939303833, 1.44]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitive_poses:
        - position: [1.00814463221432, -0.8151390538041633, 0.82]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.307874706384168, 0.1388849933970262, 0.82]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4357302038936063, -0.6353010093022545, 0.82]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
          position: [0.7354602780634542, 0.318723037898935, 0.82]
    - id: shelf_bottom
      primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 0.35]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
          position: [0.8718024551388871, -0.2482080079526142, 0.85]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_middle
    - primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 0.6]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
      id: shelf_middle_bottom
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 1.1]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 1.35]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 1.6]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8718024551388871, -0.2482080079526142, 0.9]
          orientation: [0, 0, -0.1516178630617291, 0.9884391855853322]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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