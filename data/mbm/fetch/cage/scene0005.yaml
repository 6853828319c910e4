robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6892314829438458, -0.1869502010406481, 0.5976095610574513]
          orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - position: [0.6892314829438458, -0.1869502010406481, 0.5176095610574514]
          orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
          position: [1.028547091075397, -0.2727693019350025, 0.8776095610574514]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      header:
        frame_id: base_link
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
          position: [0.7377051412483531, -0.1992100725969844, 1.227609561057451]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
          position: [0.3499158748122943, -0.1011311001462937, 0.6776095610574513]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
          position: [0.3499158748122943, -0.1011311001462937, 0.9776095610574513]
      header:
        frame_id: base_link
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
          position: [0.6034123820494914, -0.5262658091721996, 0.8776095610574514]
    - id: side_right
      primitive_poses:
        - position: [0.7750505838382002, 0.1523654070909034, 0.8776095610574514]
          orientation: [0, 0, -0.1235452020716565, 0.9923389456456265]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      header:
        frame_id: base_link
robot_model_name: fetch
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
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