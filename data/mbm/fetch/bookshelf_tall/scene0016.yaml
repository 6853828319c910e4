world:
  collision_objects:
    - primitive_poses:
        - position: [1.018746781858489, 0.2346604877525163, 1.38]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      id: Can1
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8300724762653174, 0.3019842643416007, 1.38]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
          position: [0.5274685139345054, -0.0185714823329504, 1.38]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
          position: [0.9844272801287791, 0.1178179346302854, 0.78]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      header:
        frame_id: base_link
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
          position: [0.7320062302441049, -0.03188744074530732, 0.78]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
          position: [0.483200372417336, -0.1692847041500566, 0.78]
      id: Can6
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.8116962840510638, -0.4702538486961854, 1.08]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6142559882808117, -0.4327743478486638, 1.08]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5939467164071875, 0.2077570630247058, 1.08]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
    - primitive_poses:
        - position: [0.9919527888983857, -0.2113987728669392, 0.7]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9919527888983857, -0.2113987728669392, 1]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9919527888983857, -0.2113987728669392, 1.3]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9919527888983857, -0.2113987728669392, 1.6]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.8510432965942103, -0.6911325688190063, 0.82]
          orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
      id: side_left
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.1423594185431119, 0.9898150311811127]
          position: [1.132862281202561, 0.2683350230851279, 0.82]
      header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""