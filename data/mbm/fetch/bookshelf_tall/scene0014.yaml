world:
  collision_objects:
    - primitive_poses:
        - position: [0.4092035821093508, -0.7993097252989968, 1.38]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.404585683667349, -0.5249303127314288, 1.38]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.497125904829657, -0.1561442185610567, 1.38]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.4642557953054896, -0.7458165454813521, 0.78]
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.4587952496461148, -0.4722559170553258, 0.78]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
    - primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.4332581858187676, -0.2182032563225382, 0.78]
      header:
        frame_id: base_link
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.4203406422211828, -0.7884880575655017, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can8
      primitive_poses:
        - position: [0.5361924248002745, -0.3970505662159596, 1.08]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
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
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.5533480371552044, -0.1015142507610908, 1.08]
    - primitive_poses:
        - position: [0.6132278608001352, -0.7404965142639295, 0.7]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_bottom
    - primitive_poses:
        - position: [0.6132278608001352, -0.7404965142639295, 1]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
      header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.6132278608001352, -0.7404965142639295, 1.3]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.6132278608001352, -0.7404965142639295, 1.6]
          orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
      header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.2546333823765233, -1.088935892124839, 0.82]
    - primitive_poses:
        - orientation: [0, 0, -0.389307875773263, 0.9211076906968639]
          position: [0.9718223392237472, -0.3920571364030199, 0.82]
      header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: fetch
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link