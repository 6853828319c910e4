world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - position: [0.7338650443568744, -0.289539496252902, 0.8929301119588502]
          orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6398790957810473, 0.7684755967383931]
          position: [0.8443134586349824, 0.1170059738534925, 0.94293011195885]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.8353841688354812, 0.549666526595037]
          position: [1.195641229363274, -0.374344601441805, 0.94293011195885]
      header:
        frame_id: base_link
      id: Object1
    - header:
        frame_id: base_link
      id: Object2
      primitive_poses:
        - position: [0.9201765896274094, -0.4776064740957384, 0.9929301119588501]
          orientation: [0, 0, -0.2785809501648297, 0.9604127520005451]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - header:
        frame_id: base_link
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.5897841733684377, 0.1130984371331918, 0.9929301119588501]
          orientation: [0, 0, 0.002080370008874191, 0.9999978360279718]
    - header:
        frame_id: base_link
      id: Object4
      primitive_poses:
        - position: [0.5234444390968653, -0.4197867888027777, 0.9929301119588501]
          orientation: [0, 0, -0.65776030863755, 0.7532273072459834]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.098816606558672, -0.1258231361567309, 0.9929301119588501]
          orientation: [0, 0, -0.501750457066288, 0.8650124154217504]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.662228750923363, 0.2552455668975812, 0.4429301119588501]
          orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
          position: [0.8365776212380852, 0.6134357566703114, 0.4429301119588501]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
          position: [0.9856472813526506, -1.304317678063499, 0.4429301119588501]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.1599961516673727, -0.946127488290769, 0.4429301119588501]
          orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.911112451295368, -0.3454409606965939, 0.7929301119588501]
          orientation: [0, 0, -0.2032361384021636, 0.9791297524063788]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      header:
        frame_id: base_link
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
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link