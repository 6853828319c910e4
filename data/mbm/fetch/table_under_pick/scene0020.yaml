fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8497606945576011, -0.146247757376984, 0.8003330410535398]
          orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01112354645713244, 0.9999381314432488]
          position: [0.7485142707098996, 0.2865184975030864, 0.8503330410535397]
      header:
        frame_id: base_link
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.4951018558343382, 0.8688349396458422]
          position: [1.268067167855325, -0.2035137194210495, 0.8503330410535397]
      header:
        frame_id: base_link
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [1.029657596825264, -0.5089648478282034, 0.9003330410535397]
          orientation: [0, 0, 0.5322293828452271, 0.8466001913750012]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [0.7616956182052315, 0.09347473463583145, 0.9003330410535397]
          orientation: [0, 0, 0.4777991458773523, 0.8784691094164169]
      header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.5709884163127372, -0.2559584200568663, 0.9003330410535397]
          orientation: [0, 0, 0.06843641781640496, 0.9976554799711465]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3860063870845291, 0.9224961079213011]
          position: [1.06499119384545, 0.06494932572435896, 0.9003330410535397]
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
          position: [1.654235046174142, 0.5076323430995086, 0.3503330410535396]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
          position: [0.7753145609109841, 0.7012783618677132, 0.3503330410535396]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
          position: [1.288459232945311, -1.1525507957309, 0.3503330410535396]
    - primitive_poses:
        - position: [0.4095387476821531, -0.9589047769626953, 0.3503330410535396]
          orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      id: table_leg_right_front
    - primitive_poses:
        - position: [1.031886896928147, -0.2256362169315934, 0.7003330410535397]
          orientation: [0, 0, -0.1082166416059383, 0.9941273351435076]
      header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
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