fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.1377025630057613, 1.069464531160782, 0.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.1594227220786604, 0.7401002818457095, 1.44]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [-0.03410669824852167, 0.8139136820208994, 0.44]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.4783861982224485, 0.939525540712332, 0.6899999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.2971324167176384, 0.6875768940258864, 0.6899999999999999]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.1790045553851546, 1.053711678254083, 0.9399999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [-0.1861806767513546, 0.8719157026567573, 0.9399999999999999]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.5489330021767529, 0.9126185233577807, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can7
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6046655435501989, 0.5702817266056444, 1.19]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.08351020811081816, 1.090133853538401, 1.44]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - id: leg_bl
      primitive_poses:
        - position: [0.8594466692360091, 1.008239916240346, 0.82]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [-0.07489980317928525, 1.364605837008726, 0.82]
      header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6456271167749809, 0.4476320327911691, 0.82]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
      header:
        frame_id: base_link
      id: leg_fl
    - primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [-0.2887193556403135, 0.8039979535595494, 0.82]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.2853636567978478, 0.9061189348999477, 0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.2853636567978478, 0.9061189348999477, 0.85]
      id: shelf_middle
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
          position: [0.2853636567978478, 0.9061189348999477, 0.6]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2853636567978478, 0.9061189348999477, 1.1]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2853636567978478, 0.9061189348999477, 1.35]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2853636567978478, 0.9061189348999477, 1.6]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2853636567978478, 0.9061189348999477, 0.9]
          orientation: [0, 0, 0.5672892028020715, 0.8235186460452431]