world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.8419477199122969, 0.02369872070700716, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6410771683254, -0.06763396073618003, 1.38]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.4379717413190875, -0.3958573084162734, 1.38]
      id: Can3
      header:
        frame_id: base_link
    - id: Can4
      primitive_poses:
        - position: [0.8447832593063473, 0.3242581211827614, 0.78]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.640650621140045, -0.1128467927546242, 0.78]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      id: Can5
    - id: Can6
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.4379543006094615, -0.3977059758127019, 0.78]
    - primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.8453563182234827, 0.3850007950221264, 1.08]
      header:
        frame_id: base_link
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6402410618503035, -0.1562589544203339, 1.08]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      header:
        frame_id: base_link
      id: Can8
    - primitive_poses:
        - position: [0.4455980773711016, 0.4125134010259697, 1.08]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      header:
        frame_id: base_link
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9418891476231902, 0.01701851885179282, 0.7]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      header:
        frame_id: base_link
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.9418891476231902, 0.01701851885179282, 1]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.9418891476231902, 0.01701851885179282, 1.3]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.9418891476231902, 0.01701851885179282, 1.6]
      header:
        frame_id: base_link
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9371722543727076, -0.4829592315712271, 0.82]
          orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.004716945725798056, 0.9999888751496288]
          position: [0.9466060408736729, 0.5169962692748127, 0.82]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
    child_frame_id: base_link
name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch