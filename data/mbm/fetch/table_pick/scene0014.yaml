name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
          position: [0.7808237326108427, 0.2224033586074904, 0.8341146162833164]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6691880675928322, 0.5250713097582547, 0.8841146162833164]
          orientation: [0, 0, -0.3927505560847992, 0.9196450405972301]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [1.304459366138351, 0.3280038708870132, 0.8841146162833164]
          orientation: [0, 0, 0.4105225420103351, 0.9118504496359985]
      id: Object1
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.228544990786751, 0.9735333518612929]
          position: [1.132768104351652, 0.1020699494898346, 0.9341146162833165]
    - primitive_poses:
        - position: [0.5232350080507333, 0.4488263931540779, 0.9341146162833165]
          orientation: [0, 0, 0.7709927664894439, 0.6368439008273172]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      header:
        frame_id: base_link
    - id: Object4
      primitive_poses:
        - position: [0.7259324035789123, 0.08021992556839948, 0.9341146162833165]
          orientation: [0, 0, 0.07121702060486659, 0.9974608443323307]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3546379879512241, 0.9350036884964184]
          position: [0.9804602311624337, 0.4474058064933973, 0.9341146162833165]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.299169472482986, 1.173230062761921, 0.3841146162833164]
          orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4166601547093647, 0.9966591024011151, 0.3841146162833164]
          orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
          position: [1.632692397608954, -0.4937319819215855, 0.3841146162833164]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
          position: [0.7501830798353321, -0.6703029422823918, 0.3841146162833164]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [1.024676276159159, 0.2514635602397648, 0.7341146162833163]
          orientation: [0, 0, 0.09857507636984857, 0.9951296168432927]
robot_model_name: fetch