fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
          position: [0.4792641049925907, -0.598321974750453, 0.4986578269343977]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.405656294014186, -0.6349869067907579, 0.3886578269343977]
          orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      header:
        frame_id: base_link
      id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
          position: [0.5617076803429779, -0.9482726626509023, 0.7486578269343978]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4502424043938409, -0.7244971227507991, 1.298657826934398]
          orientation: [0.2015543352121808, 0.3255712998334819, -0.4862564118434857, 0.7854513865434394]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.249604907685394, -0.3217011509306132, 0.6486578269343977]
          orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.09237053815404145, -0.7910382931195499, 0.7486578269343978]
          orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.5263738672291071, 0.8502532281022368]
          position: [0.7189420498743306, -0.4789355204619659, 0.7486578269343978]
      id: side_right
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
robot_model_name: fetch