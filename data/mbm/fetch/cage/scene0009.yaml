name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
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
robot_model_name: fetch
world:
  collision_objects:
    - id: Cube1
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
          position: [0.7009051301508158, -0.2944431996874106, 0.6171962886247]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
          position: [0.7009051301508158, -0.2944431996874106, 0.5371962886247]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.037454472547149, -0.3905397143619593, 0.8971962886247]
          orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
          position: [0.7489836076360061, -0.3081712732123462, 1.2471962886247]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
    - id: side_frontA
      primitive_poses:
        - position: [0.3643557877544826, -0.1983466850128619, 0.6971962886247001]
          orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
      id: side_frontB
      primitive_poses:
        - position: [0.3643557877544826, -0.1983466850128619, 0.9971962886247001]
          orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.6048086154762671, -0.6309925420837437, 0.8971962886247]
          orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
      header:
        frame_id: base_link
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.1386189927394352, 0.9903457854971184]
          position: [0.7970016448253645, 0.04210614270892243, 0.8971962886247]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      header:
        frame_id: base_link
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link