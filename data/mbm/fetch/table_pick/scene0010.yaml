world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.03594579516992249, -0.7649538987001281, 0.842733441237673]
          orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.8606604070261378, 0.5091794023500977]
          position: [0.4972939277246924, -0.5215499768129975, 0.892733441237673]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.7310210249461524, 0.6823549377608964]
          position: [0.2171621904110169, -1.201650634785071, 0.892733441237673]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      header:
        frame_id: base_link
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.05869737310346, -1.030879635393256, 0.942733441237673]
          orientation: [0, 0, -0.6908903830060106, 0.7229595276845088]
    - id: Object3
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2804664232154216, -0.4356328354475932, 0.942733441237673]
          orientation: [0, 0, -0.7476804871153778, 0.6640586489060368]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.6166804086729125, 0.7872136136773864]
          position: [-0.1288374569123082, -0.6215016992691362, 0.942733441237673]
      id: Object4
    - primitive_poses:
        - position: [0.3194398885044021, -1.014128429881986, 0.942733441237673]
          orientation: [-0, -0, -0.9847487939528758, 0.1739822198052328]
      header:
        frame_id: base_link
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [1.021216474245445, -1.282311044866124, 0.392733441237673]
          orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
          position: [0.8903693117243704, -0.391873500700233, 0.392733441237673]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
          position: [-0.6607211091790166, -1.52946679629482, 0.392733441237673]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
          position: [-0.7915682717000908, -0.6390292521289287, 0.392733441237673]
    - primitive_poses:
        - orientation: [0, 0, -0.6536873349949014, 0.7567647375950226]
          position: [0.1148241012726768, -0.9606701484975264, 0.7427334412376729]
      header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: fetch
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
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link