world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - position: [0.8735378983231632, -0.4414513816215569, 0.7728927991753969]
          orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8644458621811979, 0.005134920774464202, 0.8228927991753967]
          orientation: [0, 0, -0.299718865383647, 0.9540275686441871]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.7404826613272978, 0.6720754632283805]
          position: [1.278532016756961, -0.6998206944661534, 0.8228927991753967]
      header:
        frame_id: base_link
    - id: Object2
      primitive_poses:
        - position: [1.051669020895215, -0.7218878868574743, 0.8728927991753967]
          orientation: [0, 0, 0.1957347396495045, 0.980656877656166]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.7107262910154595, -0.1551345794389259, 0.8728927991753967]
          orientation: [0, 0, 0.1481186695759839, 0.9889695949436669]
      id: Object3
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1153859999239875, 0.9933207291814369]
          position: [0.5714669195021814, -0.4776485645767278, 0.8728927991753967]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3760106051189436, 0.9266153597033053]
          position: [1.093830175662836, -0.2878307878504244, 0.8728927991753967]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
          position: [1.816311468946535, 0.01723128744345828, 0.3228927991753968]
      header:
        frame_id: base_link
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
          position: [1.011496522034718, 0.4200623950150166, 0.3228927991753968]
      header:
        frame_id: base_link
    - id: table_leg_right_back
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.055408265755814, -1.502974723389975, 0.3228927991753968]
          orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
    - primitive_poses:
        - orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
          position: [0.2505933188439965, -1.100143615818416, 0.3228927991753968]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - position: [1.033452393895266, -0.5414561641874791, 0.6728927991753968]
          orientation: [0, 0, -0.2299577897114822, 0.9732006036532292]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch