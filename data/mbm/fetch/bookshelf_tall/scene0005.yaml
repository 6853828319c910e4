robot_model_name: fetch
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.18292449062362, 0.9290119913030377, 1.38]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      header:
        frame_id: base_link
      id: Can1
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.1131699073823635, 0.7317025494153574, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5290346123087573, 0.1738273671000424, 1.38]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.717142105009545, 0.53236265225527, 0.78]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.40404462259901, 0.5157320152557667, 0.78]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.2978900994287581, 0.3454490354790577, 0.78]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.5830952673806848, 0.6318906126128641, 1.08]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3056915896284517, 0.5887578093714447, 1.08]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.02395470004594755, 0.5488423571909913, 1.08]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.558361624097541, 0.7748056448846633, 0.7]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitive_poses:
        - position: [0.558361624097541, 0.7748056448846633, 1]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.558361624097541, 0.7748056448846633, 1.3]
      header:
        frame_id: base_link
      id: shelf_middle_top
    - primitive_poses:
        - position: [0.558361624097541, 0.7748056448846633, 1.6]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
          position: [0.9598047726486089, 0.4767395473804265, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      header:
        frame_id: base_link
      id: side_left
    - primitive_poses:
        - position: [0.156918475546473, 1.0728717423889, 0.82]
          orientation: [0, 0, 0.449370562560303, 0.8933454525010114]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
name: ""