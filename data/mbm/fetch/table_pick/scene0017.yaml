robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
name: ""
robot_model_name: fetch
world:
  collision_objects:
    - id: Can1
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
          position: [0.3699725449472087, -0.7960249353874577, 0.8362633572914089]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.7114287022201382, 0.7027582811019518]
          position: [0.7489399392563556, -0.5090539003526263, 0.8862633572914089]
    - primitive_poses:
        - position: [0.5785362334897952, -1.280313243088533, 0.8862633572914089]
          orientation: [0, 0, -0.02407991589709172, 0.9997100367858618]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2894850836493621, 0.9571825250935799]
          position: [0.3776914969112178, -1.095218605114453, 0.936263357291409]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.7812960869818611, 0.6241605758671659]
          position: [0.5457901319274741, -0.5045962395372322, 0.936263357291409]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.005160595825057261, 0.9999866840367078]
          position: [0.03048578930791146, -0.7529627970979326, 0.936263357291409]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1157569095493625, 0.9932775734363384]
          position: [0.696289646601374, -0.8799717533968798, 0.936263357291409]
    - primitive_poses:
        - orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
          position: [1.456851903247412, -0.907079948513958, 0.3862633572914089]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.9750692715227649, -0.1468921455544044, 0.3862633572914089]
          orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
          position: [0.0209416087682559, -1.817113808438292, 0.3862633572914089]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.4608410229563915, -1.056926005478738, 0.3862633572914089]
          orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
      header:
        frame_id: base_link
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, -0.4820196908583672, 0.8761603835056708]
          position: [0.4980054401455104, -0.9820029769963482, 0.7362633572914088]
      header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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