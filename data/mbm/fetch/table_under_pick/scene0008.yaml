name: ""
robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
          position: [0.2463457005487765, 0.7597874663921396, 0.7170993394751347]
      header:
        frame_id: base_link
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.6805868555745337, 0.732667408869242]
          position: [-0.1627849821998744, 0.8936796698228427, 0.7670993394751346]
      id: Cube
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9376717053641848, 0.3475223344756731]
          position: [0.4146770380962226, 1.350464254128189, 0.7670993394751346]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.5076469544695262, 0.9022541455589582, 0.8170993394751347]
          orientation: [0, 0, 0.9656942465633639, 0.2596817709320717]
      header:
        frame_id: base_link
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.06149746270451084, 0.6380890571046365, 0.8170993394751347]
          orientation: [0, 0, -0.07017285021430517, 0.9975348470568839]
      id: Object3
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.3323020727803724, 0.4868526292369089, 0.8170993394751347]
          orientation: [0, 0, 0.5499162593844142, 0.8352197960205767]
      id: Object4
    - header:
        frame_id: base_link
      id: Object5
      primitive_poses:
        - position: [0.1930467141652865, 0.9449406954153855, 0.8170993394751347]
          orientation: [0, 0, -0.1183218866040733, 0.9929752923162052]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - position: [-0.3342733526156155, 1.650971683306925, 0.2670993394751347]
          orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.5956373508505262, 0.7897580858604717, 0.2670993394751347]
          orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.292463442561019, 1.157284131085427, 0.2670993394751347]
          orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
      header:
        frame_id: base_link
    - id: table_leg_right_front
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
          position: [1.031099444326108, 0.2960705336389738, 0.2670993394751347]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - position: [0.3484130458552462, 0.9735211084729495, 0.6170993394751346]
          orientation: [0, 0, 0.5956490399206422, 0.8032448077900144]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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