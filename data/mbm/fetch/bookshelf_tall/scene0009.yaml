robot_model_name: fetch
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
name: ""
world:
  collision_objects:
    - id: Can1
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
          position: [0.5831902990275299, 0.7080315873893986, 1.38]
    - id: Can2
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
          position: [0.4697617605753338, 0.5415049417865704, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
          position: [0.206858113553066, 0.5059563837702692, 1.38]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
          position: [0.3375986484657347, 0.92323213165074, 0.78]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2985588119947429, 0.691522125308122, 0.78]
          orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
    - primitive_poses:
        - orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
          position: [0.1216727908228251, 0.5806003212685158, 0.78]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.7182289544876639, 0.5897034924201094, 1.08]
          orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - position: [0.3091683642999012, 0.6822254679290277, 1.08]
          orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3270437176512245, 0.4006433270961622, 1.08]
          orientation: [0, 0, 0.4128932057322264, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6296850830507928, 0.8002497699048543, 0.7]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6296850830507928, 0.8002497699048543, 1]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6296850830507928, 0.8002497699048543, 1.3]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.6296850830507928, 0.8002497699048543, 1.6]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.005739728543021, 0.470730569244689, 0.82]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
    - header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.2536304375585643, 1.12976897056502, 0.82]
          orientation: [0, 0, 0.4128932057322265, 0.9107794467708223]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
    header:
      frame_id: base_link