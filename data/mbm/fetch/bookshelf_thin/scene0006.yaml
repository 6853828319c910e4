name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [1.03734401863087, 0.08148792737163803, 0.44]
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.7733463686521024, 0.4194545802341203, 1.44]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7671936865811352, 0.3645614711345185, 0.44]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
    - primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.9800250083487049, -0.4299018451874188, 0.6899999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      header:
        frame_id: base_link
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.6754498158087651, -0.4539606383194181, 0.6899999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.035318885799283, 0.06342006100323397, 0.9399999999999999]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
      header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.7684946096817129, 0.3761680701536974, 0.9399999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [1.014530880546142, -0.1220467365919769, 1.19]
      header:
        frame_id: base_link
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.7021073226107514, -0.2161272166788329, 1.19]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [1.033764485577359, 0.04955198526287147, 1.44]
    - header:
        frame_id: base_link
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [1.165842842454538, -0.5676060412850175, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [1.27723012741343, 0.4261710326855419, 0.82]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
      id: leg_br
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.5695765980722023, -0.5007736703096821, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      id: leg_fl
    - header:
        frame_id: base_link
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.6809638830310945, 0.4930034036608772, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.9234033627428162, -0.03730131881207011, 0.35]
      id: shelf_bottom
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.9234033627428162, -0.03730131881207011, 0.85]
      id: shelf_middle
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
          position: [0.9234033627428162, -0.03730131881207011, 0.6]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9234033627428162, -0.03730131881207011, 1.1]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9234033627428162, -0.03730131881207011, 1.35]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9234033627428162, -0.03730131881207011, 1.6]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9234033627428162, -0.03730131881207011, 0.9]
          orientation: [0, 0, -0.05578048955253383, 0.9984430564560403]
robot_model_name: fetch