name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch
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
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.7998843868068409, -0.6460978886896459, 0.44]
      header:
        frame_id: base_link
    - id: Can10
      primitive_poses:
        - position: [0.7416501456582264, -0.2664909337817494, 1.44]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.6895457069507849, -0.3230654536626148, 0.44]
    - header:
        frame_id: base_link
      id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.5944622326286986, -0.8691433726027413, 0.6899999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.228265661185608, -0.8239190808615857, 0.6899999999999999]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.7652951216806064, -0.6836545943387791, 0.9399999999999999]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - id: Can6
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7026691181423712, -0.308816174603456, 0.9399999999999999]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4289197111539133, -1.048887918454001, 1.19]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - primitive_poses:
        - position: [0.3648110674033081, -0.6756593358122479, 1.19]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.760151730286016, -0.6892392413655355, 1.44]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.518261549334599, -1.247106144927854, 0.82]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      id: leg_bl
    - id: leg_br
      primitive_poses:
        - position: [1.195711475752523, -0.5115372513520381, 0.82]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.07692021318910962, -0.8406361890770996, 0.82]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      id: leg_fr
      primitive_poses:
        - position: [0.7543701396070333, -0.1050672955012838, 0.82]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.6363158444708161, -0.6760867202145688, 0.35]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
          position: [0.6363158444708161, -0.6760867202145688, 0.85]
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.6363158444708161, -0.6760867202145688, 0.6]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6363158444708161, -0.6760867202145688, 1.1]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6363158444708161, -0.6760867202145688, 1.35]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6363158444708161, -0.6760867202145688, 1.6]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6363158444708161, -0.6760867202145688, 0.9]
          orientation: [0, 0, -0.363614566831545, 0.9315494870311013]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link