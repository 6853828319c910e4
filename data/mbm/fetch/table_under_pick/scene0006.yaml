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
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.532609443306102, 0.8463611409446701]
          position: [0.4827327879698064, -0.846033871508569, 0.7899205272141694]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7235967590654617, -0.6285900375733426, 0.8399205272141692]
          orientation: [0, 0, -0.7069475108512866, 0.7072660156554744]
    - header:
        frame_id: base_link
      id: Object1
      primitive_poses:
        - position: [0.6687713130753143, -1.353748879116574, 0.8399205272141692]
          orientation: [0, 0, -0.5726857601309936, 0.8197749814084264]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [-0, -0, -0.8753359228239058, 0.4835152760916878]
          position: [0.2875141613343201, -1.131192936388824, 0.8899205272141693]
      id: Object2
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.5988652157338166, -0.6028387226039813, 0.8899205272141693]
          orientation: [0, 0, -0.8640791493740989, 0.5033559611417479]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5042446567403054, 0.8635608410232897]
          position: [0.06774600856353069, -0.6613843498230102, 0.8899205272141693]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      id: Object5
      primitive_poses:
        - orientation: [-0, -0, -0.9394376950943498, 0.3427197354046236]
          position: [0.7783734942425894, -0.9688189330791264, 0.8899205272141693]
    - header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5326094433061022, 0.8463611409446701]
          position: [1.470852521241237, -1.040787393380721, 0.3399205272141693]
    - primitive_poses:
        - orientation: [0, 0, -0.5326094433061022, 0.8463611409446701]
          position: [1.081463595619142, -0.2293835083746958, 0.3399205272141693]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.06179926154792162, -1.776299808444678, 0.3399205272141693]
          orientation: [0, 0, -0.5326094433061022, 0.8463611409446701]
    - primitive_poses:
        - orientation: [0, 0, -0.5326094433061022, 0.8463611409446701]
          position: [-0.4511881871700165, -0.9648959234386527, 0.3399205272141693]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.5326094433061022, 0.8463611409446701]
          position: [0.50983216703561, -1.002841658409687, 0.6899205272141693]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      header:
        frame_id: base_link
      id: table_top
robot_model_name: fetch
name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link