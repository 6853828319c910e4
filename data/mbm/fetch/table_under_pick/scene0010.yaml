robot_model_name: fetch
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.04587491608270199, -0.7971058322368921, 0.8373849454351064]
          orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
      id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.6746553932205317, 0.7381328473916127]
          position: [0.5288215746447373, -0.6827457492981188, 0.8873849454351064]
    - primitive_poses:
        - position: [0.1900207520688031, -1.345180615621905, 0.8873849454351064]
          orientation: [-0, -0, -0.9360277019035667, 0.3519263293206802]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.1775344206132204, -1.065180971839094, 0.9373849454351064]
          orientation: [0, 0, -0.8112983133388129, 0.5846324031163492]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.1085914702779742, 0.9940864613215834]
          position: [0.3432890098792274, -0.5106425867872528, 0.9373849454351064]
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.1928872923315065, -0.5438331634674181, 0.9373849454351064]
          orientation: [0, 0, -0.3478281742143129, 0.9375582975062071]
    - primitive_poses:
        - orientation: [-0, -0, -0.9816292091638138, 0.190798573675029]
          position: [0.2169345574791099, -0.8869646179916183, 0.9373849454351064]
      header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
          position: [0.9562442259982158, -1.366047864560383, 0.3873849454351064]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.9087870474944271, -0.4672999487305549, 0.3873849454351064]
          orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
          position: [-0.7413907261247925, -1.455689201734206, 0.3873849454351064]
    - primitive_poses:
        - position: [-0.7888479046285812, -0.5569412859043781, 0.3873849454351064]
          orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.6882113780163973, 0.7255102336761153]
          position: [0.08369816068481724, -0.9614945752323805, 0.7373849454351064]
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]