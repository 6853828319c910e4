name: ""
robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.2149236952386515, -0.8920544260853045, 0.8884227228590085]
          orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.6301179124761549, -0.8179540613695649, 0.9384227228590084]
          orientation: [0, 0, -0.6636005267202615, 0.748087121220912]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.4322295426918223, -1.326070592665013, 0.9384227228590084]
          orientation: [-0, -0, -0.8750652594346816, 0.4840049501095141]
    - header:
        frame_id: base_link
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.1250552848526197, -1.233947622002129, 0.9884227228590085]
          orientation: [0, 0, -0.3085921115943949, 0.9511944641668771]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
      id: Object3
      primitive_poses:
        - position: [0.4488334447968621, -0.7392380283140769, 0.9884227228590085]
          orientation: [0, 0, -0.04022974099097341, 0.9991904562893899]
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.03028334053301529, -0.8300272720319979, 0.9884227228590085]
          orientation: [-0, -0, -0.945525365242739, 0.3255484352328928]
    - primitive_poses:
        - orientation: [-0, -0, -0.9937758168270693, 0.1113985003924706]
          position: [0.5939774695808921, -1.141878555979492, 0.9884227228590085]
      header:
        frame_id: base_link
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
          position: [1.220350529400061, -1.369249269574135, 0.4384227228590084]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
          position: [1.027679746418195, -0.4901144850358625, 0.4384227228590084]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
          position: [-0.4402373969500086, -1.733182970762104, 0.4384227228590084]
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.6329081799318745, -0.8540481862238314, 0.4384227228590084]
          orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
    - header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.626865756060407, 0.7791272834901973]
          position: [0.2937211747340934, -1.111648727898983, 0.7884227228590084]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link