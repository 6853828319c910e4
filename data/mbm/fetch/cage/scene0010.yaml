fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.698091777658949, -0.1228786221790721, 0.5132484382554252]
          orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.698091777658949, -0.1228786221790721, 0.4332484382554252]
          orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
          position: [1.038419227941988, -0.204592920706598, 0.7932484382554252]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.7467099848422403, -0.13455209339729, 1.143248438255425]
          orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      header:
        frame_id: base_link
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
          position: [0.35776432737591, -0.04116432365154611, 0.5932484382554252]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.35776432737591, -0.04116432365154611, 0.8932484382554252]
          orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
          position: [0.616377479131423, -0.463206072462111, 0.7932484382554252]
    - primitive_poses:
        - orientation: [0, 0, -0.1175496838238503, 0.9930670026906104]
          position: [0.779806076186475, 0.2174488281039669, 0.7932484382554252]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      header:
        frame_id: base_link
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