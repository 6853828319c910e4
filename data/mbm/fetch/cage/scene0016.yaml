world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.7637374744188191, 0.2339257595407919, 0.5646405083011901]
          orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
          position: [0.7637374744188191, 0.2339257595407919, 0.48464050830119]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
          position: [1.098966485967137, 0.33453147417141, 0.8446405083011901]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      header:
        frame_id: base_link
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
          position: [0.811627333211436, 0.248298004488023, 1.19464050830119]
    - primitive_poses:
        - position: [0.4285084628705007, 0.1333200449101737, 0.6446405083011899]
          orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
          position: [0.4285084628705007, 0.1333200449101737, 0.94464050830119]
      id: side_frontB
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
          position: [0.8643431890494373, -0.1013032520075266, 0.8446405083011901]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.6631317597882009, 0.5691547710891104, 0.8446405083011901]
          orientation: [0, 0, 0.1452632509405967, 0.9893930401646098]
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
robot_model_name: fetch
name: ""
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link