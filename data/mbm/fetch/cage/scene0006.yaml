robot_model_name: fetch
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
          position: [0.7885099774232017, 0.09631337356935413, 0.4364369709672852]
      id: Cube1
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
          position: [0.7885099774232017, 0.09631337356935413, 0.3564369709672851]
      id: base
    - primitive_poses:
        - orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
          position: [1.135333556842607, 0.1433602093684979, 0.7164369709672852]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      header:
        frame_id: base_link
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8380562030545453, 0.1030343501120889, 1.066436970967285]
          orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
    - primitive_poses:
        - position: [0.4416863980037966, 0.04926653777021035, 0.5164369709672851]
          orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - position: [0.4416863980037966, 0.04926653777021035, 0.8164369709672852]
          orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8355568132223455, -0.250510205850051, 0.7164369709672852]
          orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
      header:
        frame_id: base_link
      id: side_left
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7414631416240579, 0.4431369529887592, 0.7164369709672852]
          orientation: [0, 0, 0.06736277671358368, 0.9977285484105564]
      id: side_right
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]