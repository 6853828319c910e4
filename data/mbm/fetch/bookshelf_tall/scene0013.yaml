fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - position: [0.8247375153290111, 0.4953287452848573, 1.38]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
    - header:
        frame_id: base_link
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2354344589231614, 0.7275612507116606, 1.38]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
    - header:
        frame_id: base_link
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.009384587124546762, 0.6559103567909751, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.5583650483659937, 0.7181655274064533, 0.78]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.7133827579000349, 0.3277284069542618, 0.78]
      id: Can5
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2252689611066258, 0.4753099375472672, 0.78]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      header:
        frame_id: base_link
    - id: Can7
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8275211106178381, 0.4930000983944219, 1.08]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3972397080688161, 0.5922013110711766, 1.08]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      id: Can8
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.4401416052480802, 0.295555891897015, 1.08]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.5675013334983757, 0.8409001542073311, 0.7]
      id: shelf_bottom
      header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5675013334983757, 0.8409001542073311, 1]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      id: shelf_middle_bottom
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5675013334983757, 0.8409001542073311, 1.3]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5675013334983757, 0.8409001542073311, 1.6]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      id: shelf_top
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.9510025426127634, 0.5200780499068283, 0.82]
          orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
      header:
        frame_id: base_link
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.4232941007142636, 0.9059923312592126]
          position: [0.1840001243839881, 1.161722258507834, 0.82]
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