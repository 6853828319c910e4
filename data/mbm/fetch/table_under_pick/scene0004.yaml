robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2065782728462384, 0.7748441695901709, 0.8603179413647434]
          orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
    - header:
        frame_id: base_link
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9215494102018104, 0.3882611035845535]
          position: [-0.2471672666644205, 0.7228858327965604, 0.9103179413647433]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2016513815085761, 1.231391784275283, 0.9103179413647433]
          orientation: [0, 0, 0.9725475989264738, 0.2327040348218112]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.03356998986954002, 0.9994363690501558]
          position: [0.5188746455852579, 0.9997383821083046, 0.9603179413647434]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.6978135324741258, 0.7162794663369753]
          position: [-0.06645503881710381, 0.71231393467736, 0.9603179413647434]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.413369310141974, 0.5373108985757236, 0.9603179413647434]
          orientation: [0, 0, 0.8381626347482438, 0.5454203862268829]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.3544216424540359, 0.9350857176538327]
          position: [0.03315161897022112, 0.9122711703481021, 0.9603179413647434]
      id: Object5
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
          position: [-0.5269932833959289, 1.540117199064592, 0.4103179413647433]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      id: table_leg_left_back
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
          position: [-0.6578716190674495, 0.6496842362583777, 0.4103179413647433]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
          position: [1.154935646349142, 1.292902565018386, 0.4103179413647433]
    - primitive_poses:
        - position: [1.024057310677621, 0.402469602212172, 0.4103179413647433]
          orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6536740881477724, 0.7567761799133071]
          position: [0.2485320136408463, 0.971293400638382, 0.7603179413647433]
      header:
        frame_id: base_link
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch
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