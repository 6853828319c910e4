fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
name: ""
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
          position: [0.9206887530316339, 0.03686021999769691, 0.7125619120671201]
    - primitive_poses:
        - orientation: [0, 0, 0.6942247217810638, 0.7197583175399952]
          position: [0.9036479568769833, 0.491758131783692, 0.76256191206712]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
    - id: Object1
      primitive_poses:
        - position: [1.525770636926979, 0.09766508251906281, 0.76256191206712]
          orientation: [0, 0, -0.4586895703741782, 0.8885965777730362]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6196534190706732, 0.7848755571643347]
          position: [1.201514592371933, -0.1143598149790412, 0.81256191206712]
      id: Object2
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1374423543415038, 0.9905097673587396]
          position: [0.814241521728386, 0.2745016655068883, 0.81256191206712]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7730975812726815, -0.1359978411898179, 0.81256191206712]
          orientation: [0, 0, 0.3144891429551944, 0.9492610699714318]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.4854856567434346, 0.874244632294872]
          position: [1.157507863114615, 0.1986659876563809, 0.81256191206712]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
          position: [1.590397202708498, 0.897115192334314, 0.26256191206712]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      id: table_leg_left_back
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6905377286197316, 0.9130188677802259, 0.26256191206712]
          orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.56035692686622, -0.8026193698333556, 0.26256191206712]
          orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
      id: table_leg_right_back
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6604974527774536, -0.7867156943874437, 0.26256191206712]
          orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.125447327742976, 0.05519974897343512, 0.61256191206712]
          orientation: [0, 0, -0.008835720156579152, 0.9999609642627629]
      header:
        frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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