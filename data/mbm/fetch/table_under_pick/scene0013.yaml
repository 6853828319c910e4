fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7148072561481174, 0.4173603303951801, 0.8887340659080009]
          orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.428368989153959, 0.740163483171867, 0.9387340659080008]
          orientation: [0, 0, 0.8039254228658324, 0.5947301190203775]
    - header:
        frame_id: base_link
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.4470106133599724, 0.8945286532825771]
          position: [1.190048118688395, 0.7013067282211238, 0.9387340659080008]
    - primitive_poses:
        - orientation: [0, 0, 0.1782313030708351, 0.9839886191443843]
          position: [1.040726415206049, 0.3687169519492239, 0.9887340659080008]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.43039179468017, 0.5787624306290273, 0.9887340659080008]
          orientation: [0, 0, 0.01145423885748994, 0.9999343980542901]
      header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.4626867890100674, 0.8865218188378408]
          position: [0.6648308344333891, 0.1714556085820637, 0.9887340659080008]
      header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.8303383497437917, 0.723076992495976, 0.9887340659080008]
          orientation: [0, 0, 0.8749236860728028, 0.4842608218189652]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.7307381105106953, 1.492685411718849, 0.4387340659080008]
          orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.004496062883638227, 0.9611099342385014, 0.4387340659080008]
          orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
    - primitive_poses:
        - position: [1.734825123529129, 0.1208948773121856, 0.4387340659080008]
          orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
          position: [1.008583075902072, -0.4106806001681618, 0.4387340659080008]
    - header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3106963079322734, 0.950509234167272]
          position: [0.8696605932063838, 0.5410024057753435, 0.7887340659080008]
name: ""