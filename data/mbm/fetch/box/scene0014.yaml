robot_model_name: fetch
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7532387834218922, -0.2412148145824143, 0.6201257619864357]
          orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
      header:
        frame_id: base_link
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
          position: [0.7712952442536851, -0.1853093133330392, 0.5101257619864356]
      id: base
    - header:
        frame_id: base_link
      id: side_back
      primitive_poses:
        - position: [1.104354198761092, -0.2928813023563567, 0.8701257619864357]
          orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.8664549455415157, -0.2160441673397013, 1.420125761986436]
          orientation: [0.05956880780253817, 0.3782490957756163, -0.143711692975314, 0.9125382885030534]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4382362897462777, -0.07773732430972155, 0.7701257619864356]
          orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
    - id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
          position: [0.6637232552303676, -0.5183682678404464, 0.8701257619864357]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.1555682922733506, 0.9878251396067794]
          position: [0.8788672332770027, 0.1477496411743681, 0.8701257619864357]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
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
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
name: ""