name: ""
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
world:
  collision_objects:
    - id: Can1
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
          position: [0.6775261999143525, -0.4343786200470105, 0.8023586570498059]
    - id: Cube
      primitive_poses:
        - position: [0.7048896051931439, -0.0485342059170919, 0.8523586570498058]
          orientation: [0, 0, -0.6261908440024082, 0.7796698191462534]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.8203391097236891, 0.5718773863843062]
          position: [1.224887228605396, -0.721216368780018, 0.8523586570498058]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.8033166391931224, -0.622600559735689, 0.9023586570498059]
          orientation: [0, 0, -0.2323219412780967, 0.9726389441106996]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.3599728862717454, 0.9329627651461707]
          position: [0.5514103339060247, -0.07403904551351004, 0.9023586570498059]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1539921119684561, 0.9880720770528304]
          position: [0.4101678586077848, -0.5188326456298848, 0.9023586570498059]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.6374248502435267, 0.7705125309117415]
          position: [1.062015490577665, -0.2730631177243302, 0.9023586570498059]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
          position: [1.670830937897382, 0.1000465751739616, 0.3523586570498059]
    - primitive_poses:
        - position: [0.8502050470062681, 0.469604618245908, 0.3523586570498059]
          orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      header:
        frame_id: base_link
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9727768565392609, -1.450024552064808, 0.3523586570498059]
          orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
    - primitive_poses:
        - orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
          position: [0.1521509656481474, -1.080466508992862, 0.3523586570498059]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.9114909517727645, -0.49020996690945, 0.7023586570498058]
          orientation: [0, 0, -0.2099922076714153, 0.9777030595826552]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_model_name: fetch
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link