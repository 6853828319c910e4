robot_model_name: fetch
world:
  collision_objects:
    - primitive_poses:
        - position: [0.951982871470448, -0.1857448786680802, 1.38]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
          position: [0.7553234160015807, 0.3444025522286486, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      header:
        frame_id: base_link
    - id: Can3
      primitive_poses:
        - position: [0.5524256618642838, -0.1142955433293043, 1.38]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
          position: [0.9543288946605143, 0.1861280725575535, 0.78]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7536816707848505, 0.08416614813378352, 0.78]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
          position: [0.5544383784270138, 0.2047442902632937, 0.78]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
          position: [0.9518898621751186, -0.2004879729785002, 1.08]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
          position: [0.7540462243818685, 0.1419522870675456, 1.08]
    - primitive_poses:
        - position: [0.5554228264684177, 0.3607911699511371, 1.08]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237683]
      header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.053569642177549, 0.06546197277783287, 0.7]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
    - primitive_poses:
        - position: [1.053569642177549, 0.06546197277783287, 1]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.053569642177549, 0.06546197277783287, 1.3]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_top
      primitive_poses:
        - position: [1.053569642177549, 0.06546197277783287, 1.6]
          orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
          position: [1.050415370673412, -0.4345280776944521, 0.82]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, -0.003154287196010046, 0.9999950252237684]
          position: [1.056723913681686, 0.5654520232501179, 0.82]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
name: ""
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
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link