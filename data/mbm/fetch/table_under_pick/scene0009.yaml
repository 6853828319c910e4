world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
          position: [0.7975986854526683, 0.1559961813951436, 0.8869884227200813]
      header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5280021773802689, 0.4395582973667101, 0.9369884227200812]
          orientation: [0, 0, 0.5655329726579392, 0.8247256858111517]
    - id: Object1
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.156446012158395, 0.3997526452822028, 0.9369884227200812]
          orientation: [0, 0, 0.7060731079567866, 0.7081389455609995]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.4469877530731824, 0.8945400765771132]
          position: [0.9970114512204202, 0.145983935153538, 0.9869884227200812]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - header:
        frame_id: base_link
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.487865544605052, 0.3179254369602072, 0.9869884227200812]
          orientation: [0, 0, 0.4948198068545386, 0.8689956034091525]
    - primitive_poses:
        - position: [0.6873413860215269, -0.1410340065577961, 0.9869884227200812]
          orientation: [0, 0, -0.4052564338329864, 0.9142030533951253]
      header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.5459917465871009, 0.8377905541713674]
          position: [0.9711679269999095, 0.5682870082412447, 0.9869884227200812]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitive_poses:
        - position: [1.124415095695622, 1.216305283197114, 0.4369884227200812]
          orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.278796083918867, 0.9082006144208936, 0.4369884227200812]
          orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.706390581161817, -0.3809750723811999, 0.4369884227200812]
          orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
          position: [0.8607715693850618, -0.6890797411574208, 0.4369884227200812]
      header:
        frame_id: base_link
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.9925933325403419, 0.2636127710198469, 0.7869884227200812]
          orientation: [0, 0, 0.1738150169692629, 0.9847783201695571]
      header:
        frame_id: base_link
      id: table_top
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
name: ""
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
robot_model_name: fetch