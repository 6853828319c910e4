robot_model_name: fetch
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - id: Can1
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9178075700471982, -0.5097919550890404, 0.44]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.7983643059940526, -0.05944793278950339, 1.44]
    - id: Can2
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.645201717549686, -0.3845152233530486, 0.44]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.8726957209197213, -0.6055358747832864, 0.6899999999999999]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4968070184854979, -0.6994633007440879, 0.6899999999999999]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.9622484190020703, -0.4154721443125896, 0.9399999999999999]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.7748327911216587, -0.1093904537413698, 0.9399999999999999]
      id: Can6
      header:
        frame_id: base_link
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.813700104112146, -0.7307462509302627, 1.19]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5942855908102821, -0.4925779528568658, 1.19]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [1.041416070705881, -0.2474492981265967, 1.44]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8629475641688412, -1.095456056403646, 0.82]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [1.289176852622288, -0.190840893107967, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.3201784661914335, -0.8397184833315784, 0.82]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7464077546448801, 0.06489667996410094, 0.82]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_bottom
      primitive_poses:
        - position: [0.8046776594068606, -0.5152796882197728, 0.35]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
    - primitive_poses:
        - position: [0.8046776594068606, -0.5152796882197728, 0.85]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.8046776594068606, -0.5152796882197728, 0.6]
    - primitive_poses:
        - position: [0.8046776594068606, -0.5152796882197728, 1.1]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_middle_top
    - primitive_poses:
        - orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
          position: [0.8046776594068606, -0.5152796882197728, 1.35]
      header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8046776594068606, -0.5152796882197728, 1.6]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8046776594068606, -0.5152796882197728, 0.9]
          orientation: [0, 0, -0.2183859389982797, 0.97586248091001]
      header:
        frame_id: base_link