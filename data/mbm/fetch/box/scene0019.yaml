robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
name: ""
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
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
          position: [0.774012689234946, 0.1856998180124136, 0.5515204954127166]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: base
      primitive_poses:
        - position: [0.7989384168408855, 0.01780340940405058, 0.4415204954127165]
          orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
          position: [1.145144013149923, 0.06920073505727535, 0.8015204954127166]
      id: side_back
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [-0.02819165493498481, 0.3818717741731037, 0.06801328762382758, 0.9212781183706207]
          position: [0.8978543015006105, 0.03248835959068623, 1.351520495412717]
      id: side_cap
    - header:
        frame_id: base_link
      id: side_front
      primitive_poses:
        - orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
          position: [0.4527328205318477, -0.03359391624917421, 0.7015204954127165]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - header:
        frame_id: base_link
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
          position: [0.8503357424941103, -0.3284021869049871, 0.8015204954127166]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.7475410911876608, 0.3640090057130882, 0.8015204954127166]
          orientation: [0, 0, 0.07362456588241964, 0.9972860288295556]
      id: side_right
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link