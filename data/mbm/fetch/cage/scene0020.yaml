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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7907586993862286, -0.2228041872094961, 0.4868137728920756]
          orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
      header:
        frame_id: base_link
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
          position: [0.7907586993862286, -0.2228041872094961, 0.4068137728920756]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.132529552767083, -0.2982540631492376, 0.7668137728920756]
          orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      header:
        frame_id: base_link
      id: side_back
    - header:
        frame_id: base_link
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
          position: [0.8395831070120648, -0.2335827409151734, 1.116813772892076]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.448987846005374, -0.1473543112697546, 0.5668137728920756]
          orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
      id: side_frontA
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
          position: [0.448987846005374, -0.1473543112697546, 0.8668137728920756]
    - id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7153088234464871, -0.5645750405903507, 0.7668137728920756]
          orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - header:
        frame_id: base_link
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.8662085753259701, 0.1189666661713585, 0.7668137728920756]
          orientation: [0, 0, -0.1084247376830411, 0.9941046606159554]