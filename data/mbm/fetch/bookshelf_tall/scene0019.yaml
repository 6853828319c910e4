robot_model_name: fetch
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.9520454834139782, 0.2149489437212766, 1.38]
    - primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.7137151401670661, 0.2277362169137207, 1.38]
      id: Can2
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.5262051495895443, 0.152510193784912, 1.38]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.8417776402937199, 0.4059164565676435, 0.78]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.7694968989952432, 0.1311305026440109, 0.78]
      id: Can5
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6579712600796203, -0.07568912240454623, 0.78]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
    - header:
        frame_id: base_link
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.6133571931469665, 0.8015067160714731, 1.08]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
          position: [0.8415226256525464, 0.006392650778197895, 1.08]
      header:
        frame_id: base_link
      id: Can8
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4936004691651439, 0.2089766535578471, 1.08]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681346]
      id: Can9
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9072664036236122, 0.4924823800778868, 0.7]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
    - primitive_poses:
        - orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
          position: [0.9072664036236122, 0.4924823800778868, 1]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9072664036236122, 0.4924823800778868, 1.3]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
    - primitive_poses:
        - position: [0.9072664036236122, 0.4924823800778868, 1.6]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
      header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.157287997213742, 0.05948214596865203, 0.82]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.6572448100334827, 0.9254826141871215, 0.82]
          orientation: [0, 0, 0.2588431298890609, 0.9659193724681345]
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
name: ""