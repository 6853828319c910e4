fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [1.00854712855884, -0.4271085308537366, 0.44]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.8637102717168998, -0.1234010150377079, 1.44]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.7680578493219978, -0.2477068066311275, 0.44]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6922171588249412, -0.8381974119084674, 0.6899999999999999]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.3833272454163198, -0.7476862224295772, 0.6899999999999999]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.9081346425526513, -0.5576002972549154, 0.9399999999999999]
    - primitive_poses:
        - position: [0.8778172376836474, -0.1050682062329469, 0.9399999999999999]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      header:
        frame_id: base_link
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.8177833671639366, -0.6750169452337941, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.4932610877943571, -0.6048209090631227, 1.19]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [1.117173330428227, -0.2859425710893925, 1.44]
      header:
        frame_id: base_link
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.7261269303420598, -1.122083919762492, 0.82]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.335968192517833, -0.329560333395588, 0.82]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
      id: leg_br
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.2506127785219173, -0.7561791624570278, 0.82]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - position: [0.8604540406976909, 0.03634442390987613, 0.82]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7932904855198754, -0.5428697479263079, 0.35]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - primitive_poses:
        - position: [0.7932904855198754, -0.5428697479263079, 0.85]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
      header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.7932904855198754, -0.5428697479263079, 0.6]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.7932904855198754, -0.5428697479263079, 1.1]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.7932904855198754, -0.5428697479263079, 1.35]
      header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
          position: [0.7932904855198754, -0.5428697479263079, 1.6]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7932904855198754, -0.5428697479263079, 0.9]
          orientation: [0, 0, -0.3220841610768032, 0.9467110399606904]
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
robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
name: ""