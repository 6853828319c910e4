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
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8159817821302606, -0.4110384000295966, 1.38]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.648420455958897, -0.2947055432483489, 1.38]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.6028879412893922, 0.1032639422442836, 1.38]
      id: Can3
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9641593777682552, -0.06905163499904521, 0.78]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      header:
        frame_id: base_link
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.582534908834349, -0.4467662176463792, 0.78]
      header:
        frame_id: base_link
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.5077066297629442, -0.1164099475913848, 0.78]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.7486092201882102, -0.5665310331174722, 1.08]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7814945987229568, 0.01242317885804078, 1.08]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can8
    - header:
        frame_id: base_link
      id: Can9
      primitive_poses:
        - position: [0.4537241305189315, -0.2409989598859695, 1.08]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9568967305921811, -0.3373416452984798, 0.7]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      header:
        frame_id: base_link
      id: shelf_bottom
    - id: shelf_middle_bottom
      header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9568967305921811, -0.3373416452984798, 1]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.9568967305921811, -0.3373416452984798, 1.3]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [0.9568967305921811, -0.3373416452984798, 1.6]
      id: shelf_top
    - id: side_left
      primitive_poses:
        - position: [0.7581118389204232, -0.7961276159242689, 0.82]
          orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      header:
        frame_id: base_link
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.2030123872432684, 0.9791761693514549]
          position: [1.155681622263939, 0.1214443253273094, 0.82]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch