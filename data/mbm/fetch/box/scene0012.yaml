robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7612015592581506, -0.1793020457076448, 0.5803054797173104]
          orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7742952758791152, -0.06255472012532413, 0.4703054797173104]
          orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      header:
        frame_id: base_link
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.1221145736565, -0.1015641560818566, 0.8303054797173104]
          orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_cap
      primitive_poses:
        - orientation: [0.02137208964079736, 0.3823140791319002, -0.05156086378093147, 0.9223451935192578]
          position: [0.8736722181012251, -0.07370027325576196, 1.38030547971731]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
          position: [0.4264759781017302, -0.02354528416879168, 0.7303054797173103]
      id: side_front
    - id: side_left
      primitive_poses:
        - position: [0.7352858399225828, -0.4103740179027091, 0.8303054797173104]
          orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.05581477303949241, 0.9984411405338574]
          position: [0.8133047118356476, 0.2852645776520608, 0.8303054797173104]
      header:
        frame_id: base_link
      id: side_right
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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