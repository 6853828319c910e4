robot_model_name: fetch
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.5576776822033804, 0.9461716857438305, 0.44]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - position: [0.4693209299062723, 0.6436801498777416, 1.44]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      header:
        frame_id: base_link
    - id: Can2
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.3738521761646048, 0.7083425963558142, 0.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.9361995000251883, 0.6897930715229273, 0.6899999999999999]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.899873726608585, 0.3520601581882861, 0.6899999999999999]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.5967837433839168, 0.9196845526353671, 0.9399999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.3128635021875336, 0.7496511576625043, 0.9399999999999999]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.8468673312427436, 0.7502991151892734, 1.19]
      header:
        frame_id: base_link
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.7936667758482975, 0.4239957496774101, 1.19]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.6064458745532629, 0.9131402434754029, 1.44]
    - primitive_poses:
        - position: [1.223246926793598, 0.7369294042199451, 0.82]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.3952882299227904, 1.297718487811979, 0.82]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.8867734766383779, 0.2401541860974601, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.05881477976756994, 0.8009432696894944, 0.82]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
    - primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.6410308532805842, 0.7689363369547197, 0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.6410308532805842, 0.7689363369547197, 0.85]
      header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.6410308532805842, 0.7689363369547197, 0.6]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6410308532805842, 0.7689363369547197, 1.1]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_top
      primitive_poses:
        - position: [0.6410308532805842, 0.7689363369547197, 1.35]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
    - primitive_poses:
        - position: [0.6410308532805842, 0.7689363369547197, 1.6]
          orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
      header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4686208042799453, 0.8833994237014291]
          position: [0.6410308532805842, 0.7689363369547197, 0.9]
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link