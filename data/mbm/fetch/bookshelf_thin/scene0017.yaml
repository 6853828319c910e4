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
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.3671199061421161, 1.046584804106652, 0.44]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.1864026536199476, 0.8066518092351043, 1.44]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2659810238853006, 0.7402098182307613, 0.44]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.7110092847535893, 0.7594628773317769, 0.6899999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.7790297712179287, 0.311852462564919, 0.6899999999999999]
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.6138790568442185, 0.840559357537202, 0.9399999999999999]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.318408038751708, 0.696437179528521, 0.9399999999999999]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - primitive_poses:
        - position: [0.9909687593481353, 0.5257176419045319, 1.19]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.5654025892710691, 0.4902151917068617, 1.19]
      id: Can8
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5856544905542971, 0.8641247607150163, 1.44]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      id: Can9
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [1.171651882892735, 0.6354063343111989, 0.82]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4040319205176235, 1.276311626349916, 0.82]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.7871087076695044, 0.1748343568861321, 0.82]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.01948874529439334, 0.815739648924849, 0.82]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.423730284474265, 0.905788411285637]
          position: [0.595570314093564, 0.7255729916180239, 0.35]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 0.85]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 0.6]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 1.1]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 1.35]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 1.6]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.595570314093564, 0.7255729916180239, 0.9]
          orientation: [0, 0, 0.423730284474265, 0.905788411285637]
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
robot_model_name: fetch