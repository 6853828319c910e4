name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9946834201065138, -0.4126257196940629, 0.44]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
    - id: Can10
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.6559949988372673, -0.3196921335758662, 1.44]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6759804711671494, -0.3008408544321162, 0.44]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.4873315995973235, -0.891184876797802, 0.6899999999999999]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2035072585743605, -0.7465007953890148, 0.6899999999999999]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      header:
        frame_id: base_link
      id: Can4
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9317208738140467, -0.4720150859381571, 0.9399999999999999]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.5249629002695319, -0.443288044951873, 0.9399999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - id: Can7
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.4450733509403488, -0.9310449325627851, 1.19]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.2589359803615772, -0.6942177024630724, 1.19]
    - header:
        frame_id: base_link
      id: Can9
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.9434876300051324, -0.4609161035416818, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.4627643555799974, -1.189292001834063, 0.82]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [1.190211422048436, -0.5031281981497948, 0.82]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
      id: leg_br
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.05106607336943655, -0.7528237619529994, 0.82]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.7785131398378755, -0.0666599582687315, 0.82]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6206387477089365, -0.6279759800513971, 0.35]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6206387477089365, -0.6279759800513971, 0.85]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.6206387477089365, -0.6279759800513971, 0.6]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.6206387477089365, -0.6279759800513971, 1.1]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - position: [0.6206387477089365, -0.6279759800513971, 1.35]
          orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
      header:
        frame_id: base_link
    - id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.6206387477089365, -0.6279759800513971, 1.6]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.3961288908396685, 0.9181949149511415]
          position: [0.6206387477089365, -0.6279759800513971, 0.9]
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