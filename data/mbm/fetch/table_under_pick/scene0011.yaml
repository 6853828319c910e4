fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7928456512865129, 0.2195761093164956, 0.7030720377672386]
          orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.6381846199660497, 0.7698833618404729]
          position: [0.6601131122827822, 0.5415713579575464, 0.7530720377672385]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.150323458671816, 0.3853394804098735, 0.7530720377672385]
          orientation: [0, 0, 0.2895777488039616, 0.9571544950516765]
      id: Object1
    - primitive_poses:
        - position: [1.034077551512948, 0.1288766630205862, 0.8030720377672386]
          orientation: [0, 0, -0.2006874789580347, 0.9796553147865164]
      id: Object2
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [0.4097914820549372, 0.3548386633540266, 0.8030720377672386]
          orientation: [0, 0, 0.6530690996899046, 0.7572983236679041]
      header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5661975487295419, 0.8242695771485552]
          position: [0.6536700415768909, -0.05933705362790476, 0.8030720377672386]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.1453243754094305, 0.9893840639063572]
          position: [0.9880809006423139, 0.4357097967837012, 0.8030720377672386]
    - primitive_poses:
        - orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
          position: [1.149719531337502, 1.241079598229974, 0.2530720377672385]
      id: table_leg_left_back
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.2809973142623704, 1.005873923213262, 0.2530720377672385]
          orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      id: table_leg_right_back
      primitive_poses:
        - position: [1.593996917480181, -0.399840145134164, 0.2530720377672385]
          orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
          position: [0.7252747004050492, -0.6350458201508764, 0.2530720377672385]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.9374971158712757, 0.3030168890395489, 0.6030720377672385]
          orientation: [0, 0, 0.1318201277095843, 0.9912736523940444]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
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
name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch