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
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7761760608474001, -0.09523346902101437, 0.550722771655936]
          orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      header:
        frame_id: base_link
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
          position: [0.7487391666488274, 0.09404336206093186, 0.4407227716559359]
    - id: side_back
      primitive_poses:
        - position: [1.095118955407275, 0.1442533405478129, 0.800722771655936]
          orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_cap
      primitive_poses:
        - orientation: [-0.02753694519787009, 0.3819195438403966, 0.06643377901522704, 0.9213933642520272]
          position: [0.8477048205798124, 0.1083890702000407, 1.350722771655936]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
          position: [0.4023593778903795, 0.04383338357405085, 0.7007227716559359]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      header:
        frame_id: base_link
      id: side_front
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7989491451357085, -0.252336426697516, 0.800722771655936]
          orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.07191474358623912, 0.9974107828046204]
          position: [0.6985291881619464, 0.4404231508193797, 0.800722771655936]
      header:
        frame_id: base_link
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch
name: ""