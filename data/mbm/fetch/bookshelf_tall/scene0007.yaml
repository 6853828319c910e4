world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8766813340205619, 0.3455255116740211, 1.38]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      id: Can1
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.6127337114204742, 0.598101872270054, 1.38]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.5710036719567055, -0.1066289808999401, 1.38]
      id: Can3
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8515752098438111, 0.4536820015651269, 0.78]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      id: Can4
      header:
        frame_id: base_link
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.7255644826188454, 0.1120300246758693, 0.78]
    - primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.4506400368901792, 0.4118942362912154, 0.78]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can6
    - id: Can7
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8868722735573558, 0.3016232254735566, 1.08]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
    - id: Can8
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6419246771865159, 0.4723479975756005, 1.08]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.4434953829671248, 0.4426732081613483, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.9853148436538717, 0.3197867066400364, 0.7]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
          position: [0.9853148436538717, 0.3197867066400364, 1]
      id: shelf_middle_bottom
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.9853148436538717, 0.3197867066400364, 1.3]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.9853148436538717, 0.3197867066400364, 1.6]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_top
    - header:
        frame_id: base_link
      id: side_left
      primitive_poses:
        - position: [1.098372722089638, -0.1672635126634801, 0.82]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
      primitive_poses:
        - position: [0.8722569652181055, 0.8068369259435529, 0.82]
          orientation: [0, 0, 0.1137971031989985, 0.9935040107133521]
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
name: ""
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch