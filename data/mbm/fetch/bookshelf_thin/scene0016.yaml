name: ""
robot_model_name: fetch
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.015276286779002, 0.3550091555057009, 0.44]
      header:
        frame_id: base_link
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.7209218488800304, 0.1858372054195332, 1.44]
    - primitive_poses:
        - position: [0.7145288070491993, 0.3715625400263933, 0.44]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.036256844184358, -0.2545005501177173, 0.6899999999999999]
      id: Can3
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7315809957231688, -0.1238234641725734, 0.6899999999999999]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.019268389992731, 0.2390338929039045, 0.9399999999999999]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.7211954521764765, 0.1778887099886224, 0.9399999999999999]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.029000165870124, -0.04368556662337632, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      header:
        frame_id: base_link
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.7331259262044553, -0.1687054997002461, 1.19]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.012993974798075, 0.4213129851303939, 1.44]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.241593079544576, -0.4060832387078182, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [1.20719143085812, 0.5933248493961623, 0.82]
      header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.6419482266821879, -0.4267242279196919, 0.82]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6075465779957316, 0.5726838601842885, 0.82]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9245698287701539, 0.08330031073823521, 0.35]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.9245698287701539, 0.08330031073823521, 0.85]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9245698287701539, 0.08330031073823521, 0.6]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.9245698287701539, 0.08330031073823521, 1.1]
    - primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.9245698287701539, 0.08330031073823521, 1.35]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
          position: [0.9245698287701539, 0.08330031073823521, 1.6]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9245698287701539, 0.08330031073823521, 0.9]
          orientation: [0, 0, 0.01720337025148709, 0.9998520110756343]
      header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]