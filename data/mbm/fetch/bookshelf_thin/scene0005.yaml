fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
          position: [0.2803797049460214, 1.030098581153945, 0.44]
      id: Can1
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.03632034338055765, 0.832878973481581, 1.44]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
      header:
        frame_id: base_link
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
          position: [0.1228456537637498, 0.7744878067548082, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8380838674237355, 0.6537347566125279, 0.6899999999999999]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6344229419996695, 0.4292524692712164, 0.6899999999999999]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
      id: Can4
    - primitive_poses:
        - position: [0.4545883844879176, 0.9125347376111452, 0.9399999999999999]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
      header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
          position: [0.1854870502104194, 0.7322145781732915, 0.9399999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
          position: [0.8547941602576399, 0.6424579002730764, 1.19]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7514287269154538, 0.3502917089485163, 1.19]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3802938026825056, 0.9626720592096861, 1.44]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.078729156857119, 0.7326177236779607, 0.82]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2498208803428591, 1.292002268625494, 0.82]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.743098429888599, 0.2352727577694047, 0.82]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.08580984662566105, 0.7946573027169381, 0.82]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 0.35]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 0.85]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 0.6]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 1.1]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 1.35]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 1.6]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.496459655115729, 0.7636375131974494, 0.9]
          orientation: [0, 0, 0.4693694999957211, 0.8830018530409587]
name: ""
robot_model_name: fetch