world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4435345059178328, 0.896257296796084]
          position: [0.5992928318545736, 0.7074320925600557, 0.7712042850974373]
      id: Can1
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.2281614012863155, 0.9736233229350378]
          position: [0.254318177394898, 0.8843923466454013, 0.8212042850974373]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.8729058014388575, 0.4878887801685806]
          position: [0.9814356217476803, 1.078291622085541, 0.8212042850974373]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.6145986144130795, 0.7888399984543905]
          position: [0.9065884534553125, 0.653004164457324, 0.8712042850974373]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      header:
        frame_id: base_link
      id: Object2
    - id: Object3
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.06315778520011116, 0.9980035541863649]
          position: [0.3272537961390908, 0.6570480810075029, 0.8712042850974373]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.4190958805872658, 0.9079419821083196]
          position: [0.581957510529435, 0.458727483607921, 0.8712042850974373]
      id: Object4
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.8007502145562798, 0.5989984089194825]
          position: [0.4730060587469747, 1.037951713126355, 0.8712042850974373]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [0.2954265284717425, 1.745107137371086, 0.3212042850974372]
          orientation: [0, 0, 0.4435345059178329, 0.896257296796084]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.2504723272366604, 1.02956927021362, 0.3212042850974372]
          orientation: [0, 0, 0.4435345059178329, 0.896257296796084]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4435345059178329, 0.896257296796084]
          position: [1.646998055324735, 0.7139648543663252, 0.3212042850974372]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [1.101099199616332, -0.001573012791141387, 0.3212042850974372]
          orientation: [0, 0, 0.4435345059178329, 0.896257296796084]
    - header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.4435345059178329, 0.896257296796084]
          position: [0.6982628640440371, 0.8717670622899724, 0.6712042850974372]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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