name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch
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
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.811780438023186, -0.1810541978582934, 0.7523656001784204]
          orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
      id: Can1
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.8292742910082112, 0.1847260447748521, 0.8023656001784203]
          orientation: [0, 0, 0.204552623971737, 0.9788555685218719]
      id: Cube
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.276027181492753, -0.2982571701016948, 0.8023656001784203]
          orientation: [0, 0, -0.2245910407409352, 0.9744531104259987]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.4068754053262718, 0.913483664079759]
          position: [0.9844159548281526, -0.4923013757528962, 0.8523656001784203]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5027084790288889, 0.8644560053076508]
          position: [0.6995923683757437, 0.1736230737238196, 0.8523656001784203]
      id: Object3
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.6592008906077801, 0.7519668781415241]
          position: [0.5786441445433637, -0.3874724475634426, 0.8523656001784203]
      id: Object4
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      id: Object5
      primitive_poses:
        - position: [1.018566728908246, 0.05220417685744072, 0.8523656001784203]
          orientation: [0, 0, 0.1226707891704357, 0.9924474179946777]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.673176247032833, 0.4664679475770906, 0.3023656001784203]
          orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8090799902065318, 0.7181376893792691, 0.3023656001784203]
          orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
    - primitive_poses:
        - orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
          position: [1.197800068073162, -1.165713870872589, 0.3023656001784203]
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
        - orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
          position: [0.3337038112468613, -0.9140441290704105, 0.3023656001784203]
    - header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.1412321634238756, 0.989976502758834]
          position: [1.003440029139847, -0.22378809074666, 0.6523656001784203]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box