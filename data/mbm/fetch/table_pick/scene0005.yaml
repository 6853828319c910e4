robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch
name: ""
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
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.5635074837094852, 0.5543214929055748, 0.7159920872056441]
          orientation: [0, 0, 0.3815834649580092, 0.9243343871514462]
      id: Can1
    - header:
        frame_id: base_link
      id: Cube
      primitive_poses:
        - position: [0.3317671013873847, 0.8156615629665209, 0.765992087205644]
          orientation: [0, 0, 0.7135643185482404, 0.7005897253705519]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8878967602596342, 0.9637159607689187, 0.765992087205644]
          orientation: [0, 0, 0.1120847857777923, 0.9936986468729573]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.3309210428043137, 0.9436584463826441]
          position: [0.9665883344867435, 0.607640272531548, 0.8159920872056441]
      header:
        frame_id: base_link
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.6205110833198484, 0.7841976762763507]
          position: [0.1642665769440587, 0.6238679113459911, 0.8159920872056441]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3114723508590483, 0.9502552155344047]
          position: [0.5612465153349702, 0.3030410963486105, 0.8159920872056441]
      header:
        frame_id: base_link
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.5719400658979867, 0.9056492090848675, 0.8159920872056441]
          orientation: [0, 0, 0.4701428395168781, 0.8825903412404914]
      id: Object5
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.4096216028463828, 1.668545824457646, 0.265992087205644]
          orientation: [0, 0, 0.3815834649580093, 0.9243343871514462]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.3815834649580093, 0.9243343871514462]
          position: [-0.2282877038407686, 1.03366653164529, 0.265992087205644]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.608838044825278, 0.4636060229374716, 0.265992087205644]
          orientation: [0, 0, 0.3815834649580093, 0.9243343871514462]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.3815834649580093, 0.9243343871514462]
          position: [0.9709287381381267, -0.1712732698748848, 0.265992087205644]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - id: table_top
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6902751704922547, 0.7486362772913808, 0.615992087205644]
          orientation: [0, 0, 0.3815834649580093, 0.9243343871514462]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link