robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
world:
  collision_objects:
    - id: Can1
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.839534132203527, -0.3757102858421761, 0.7597853124893214]
          orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - header:
        frame_id: base_link
      id: Cube
      primitive_poses:
        - position: [0.9195461818038189, -0.05038357170904972, 0.8097853124893213]
          orientation: [0, 0, -0.6964117602618523, 0.7176424319736037]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.7895455891437798, 0.613691911844699]
          position: [1.401393182894406, -0.5288658126730962, 0.8097853124893213]
      header:
        frame_id: base_link
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4194421150744857, 0.9077820840388082]
          position: [0.9297940919221169, -0.5533560487988115, 0.8597853124893213]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8094941929569167, -0.1430618727993217, 0.8597853124893213]
          orientation: [0, 0, -0.7159940095665692, 0.6981064233086441]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.5768323027870064, -0.4904719584285664, 0.8597853124893213]
          orientation: [0, 0, -0.6306012350765205, 0.7761070044265592]
      id: Object4
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.2983380951832268, 0.9544602563556243]
          position: [1.225088731794608, -0.3085818970973775, 0.8597853124893213]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.796406954639248, 0.1387703483801097, 0.3097853124893213]
          orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
          position: [0.9637003000282673, 0.480237224323572, 0.3097853124893213]
      id: table_leg_left_front
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
          position: [1.151413966746042, -1.434119999218411, 0.3097853124893213]
    - primitive_poses:
        - position: [0.3187073121350605, -1.092653123274948, 0.3097853124893213]
          orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
      header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.1933525067920977, 0.9811293534071905]
          position: [1.057557133387155, -0.4769413874474193, 0.6597853124893213]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]