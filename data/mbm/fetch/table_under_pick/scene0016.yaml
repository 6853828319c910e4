robot_model_name: fetch
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.5088815041846914, 0.8608365783926272]
          position: [0.4384499915495401, 0.6553172867004694, 0.8176284035307819]
      header:
        frame_id: base_link
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.3179459092102737, 0.9481088538856982]
          position: [-0.02400319243394178, 0.8086977779844494, 0.8676284035307819]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6316149378662123, 1.09177515310073, 0.8676284035307819]
          orientation: [0, 0, 0.7569047939105562, 0.6535251586245308]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.7483024712419704, 0.8076189403446468, 0.9176284035307819]
          orientation: [0, 0, -0.2181959292622826, 0.9759049833120891]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.9494003080699092, 0.3140685514927616]
          position: [0.1328769816045381, 0.5303478264048269, 0.9176284035307819]
      header:
        frame_id: base_link
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.6935381456962049, 0.7204199056552154]
          position: [0.5992723082364586, 0.341974032618106, 0.9176284035307819]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4689620345234035, 0.8832183253169456]
          position: [0.2965705581944545, 0.9556793040011963, 0.9176284035307819]
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.006146725529065755, 1.642263475507482, 0.3676284035307818]
          orientation: [0, 0, 0.5088815041846915, 0.8608365783926272]
    - id: table_leg_left_front
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4277245809286407, 0.8537486123421242, 0.3676284035307818]
          orientation: [0, 0, 0.5088815041846915, 0.8608365783926272]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.495563689285853, 0.8227287855318142, 0.3676284035307818]
          orientation: [0, 0, 0.5088815041846915, 0.8608365783926272]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.061692382828146, 0.03421392236645651, 0.3676284035307818]
          orientation: [0, 0, 0.5088815041846915, 0.8608365783926272]
      header:
        frame_id: base_link
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5088815041846915, 0.8608365783926272]
          position: [0.5339195541786059, 0.8382386989369692, 0.7176284035307818]