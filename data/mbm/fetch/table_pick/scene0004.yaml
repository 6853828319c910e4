world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
          position: [0.363151700071753, 0.7400680488973044, 0.8264689488997665]
      header:
        frame_id: base_link
      id: Can1
    - primitive_poses:
        - position: [-0.04433033593473135, 0.933512632121984, 0.8764689488997665]
          orientation: [0, 0, -0.1673160961390333, 0.9859033035611524]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.1618221138603901, 0.9868199448054114]
          position: [0.6271794854713232, 1.173343452212355, 0.8764689488997665]
      header:
        frame_id: base_link
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [0.5959025876088856, 0.9852221413314899, 0.9264689488997665]
          orientation: [0, 0, -0.01518351773704911, 0.9998847237502575]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.02204189484518515, 0.7095439077850356, 0.9264689488997665]
          orientation: [0, 0, 0.009902026983183522, 0.9999509737290245]
      header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4752476026979601, 0.55966752545934, 0.9264689488997665]
          orientation: [0, 0, 0.1916751798745575, 0.9814584175705338]
    - header:
        frame_id: base_link
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.2819169706274394, 1.007792537775025, 0.9264689488997665]
          orientation: [0, 0, 0.9558372460647305, 0.2938965107574295]
    - header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
          position: [-0.08982916497116547, 1.751368255713063, 0.3764689488997665]
    - primitive_poses:
        - position: [-0.5122655430834939, 0.9566686228659491, 0.3764689488997665]
          orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
      header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.411270141517828, 0.9534328748342206, 0.3764689488997665]
          orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9888337634054994, 0.1587332419871066, 0.3764689488997665]
          orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
    - primitive_poses:
        - position: [0.4495022992171669, 0.9550507488500849, 0.7264689488997664]
          orientation: [0, 0, 0.515085549468172, 0.8571387733203248]
      header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
robot_model_name: fetch
name: ""