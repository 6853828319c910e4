world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7848623807012802, 0.1417136672667457, 0.5803258067610153]
          orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
      id: Cube1
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
          position: [0.7848623807012802, 0.1417136672667457, 0.5003258067610152]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      header:
        frame_id: base_link
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
          position: [1.133927703084038, 0.1672753712361877, 0.8603258067610153]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.8347288553273884, 0.1453653392623803, 1.210325806761015]
          orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
    - primitive_poses:
        - orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
          position: [0.4357970583185224, 0.1161519632973037, 0.6603258067610153]
      id: side_frontA
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
          position: [0.4357970583185224, 0.1161519632973037, 0.9603258067610153]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8104240846707222, -0.2073516551160121, 0.8603258067610153]
          orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.03654112394162869, 0.9993321501188094]
          position: [0.7593006767318382, 0.4907789896495035, 0.8603258067610153]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""