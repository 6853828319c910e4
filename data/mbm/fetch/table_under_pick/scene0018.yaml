name: ""
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6857333058898154, 0.7278528925500161]
          position: [0.06311676746557787, 0.9290074291376871, 0.7865221512800148]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
      id: Cube
      primitive_poses:
        - position: [-0.3045315793815275, 0.7012706248021885, 0.8365221512800147]
          orientation: [0, 0, 0.7356073231340567, 0.6774081975821872]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      header:
        frame_id: base_link
      id: Object1
      primitive_poses:
        - position: [0.0461815558718156, 1.460757321514531, 0.8365221512800147]
          orientation: [0, 0, 0.3567252842697939, 0.9342093296272709]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.5481360427404416, 0.8363891908967075]
          position: [0.2248260380807111, 1.145564810883245, 0.8865221512800148]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.1300239902451898, 0.9915108481306288]
          position: [-0.1893790973514514, 0.5993210713873661, 0.8865221512800148]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      header:
        frame_id: base_link
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.3014018606447429, 0.6020912028961857, 0.8865221512800148]
          orientation: [0, 0, 0.5894548786806136, 0.8078013035391953]
    - primitive_poses:
        - orientation: [0, 0, 0.9082268084906305, 0.4184782722423276]
          position: [-0.2155500849690876, 1.091283296176805, 0.8865221512800148]
      id: Object5
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.6857333058898152, 0.7278528925500161]
          position: [-0.7704117073196574, 1.580321760636404, 0.3365221512800147]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.8239974070678227, 0.6819184142587873, 0.3365221512800147]
          orientation: [0, 0, 0.6857333058898152, 0.7278528925500161]
      id: table_leg_left_front
      header:
        frame_id: base_link
    - id: table_leg_right_back
      primitive_poses:
        - position: [0.9265723913936182, 1.479104327778758, 0.3365221512800147]
          orientation: [0, 0, 0.6857333058898152, 0.7278528925500161]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.872986691645453, 0.5807009814011417, 0.3365221512800147]
          orientation: [0, 0, 0.6857333058898152, 0.7278528925500161]
      id: table_leg_right_front
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6857333058898152, 0.7278528925500161]
          position: [0.05128749216289781, 1.080511371018773, 0.6865221512800147]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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