world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.8601890485176866, 0.2100291860688852, 0.8924307681349513]
          orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
    - primitive_poses:
        - orientation: [0, 0, 0.1778168737682637, 0.9840635952027093]
          position: [0.6934938299177792, 0.6493182744933689, 0.9424307681349512]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.515447279900495, 0.2240816098936105, 0.9424307681349512]
          orientation: [0, 0, 0.6683921365399365, 0.7438090829047324]
    - id: Object2
      primitive_poses:
        - position: [1.16243955505511, 0.07261221336043766, 0.9924307681349512]
          orientation: [0, 0, 0.6249631261511019, 0.7806542710774353]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.007816718640130265, 0.9999694489881683]
          position: [0.5965461273747314, 0.3668711637363179, 0.9924307681349512]
      header:
        frame_id: base_link
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6718486681216445, -0.1148161798828191, 0.9924307681349512]
          orientation: [0, 0, 0.4129740518906436, 0.910742791607501]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7658827255086105, 0.6429802880085068]
          position: [1.013642789372632, 0.3709775987278505, 0.9924307681349512]
      header:
        frame_id: base_link
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.365808287736421, 1.157224824696489, 0.4424307681349512]
          orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.4865044354012236, 0.9653271038437357, 0.4424307681349512]
          orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
    - primitive_poses:
        - position: [1.728281760458288, -0.5036824519366621, 0.4424307681349512]
          orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.8489779081230904, -0.6955801727894151, 0.4424307681349512]
          orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
      header:
        frame_id: base_link
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1072280738136201, 0.9942344493057061]
          position: [1.107393097929756, 0.2308223259535369, 0.7924307681349512]
      header:
        frame_id: base_link
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]