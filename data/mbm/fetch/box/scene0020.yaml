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
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7238193896611341, -0.04968191605018996, 0.5039127186914536]
          orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
      header:
        frame_id: base_link
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
          position: [0.6862206030141469, 0.111303833398247, 0.3939127186914536]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
          position: [1.027048413301605, 0.1909053643801089, 0.7539127186914536]
    - id: side_cap
      primitive_poses:
        - orientation: [-0.04383139756805404, 0.3803940455702722, 0.1057446771615716, 0.9177130498875494]
          position: [0.7835999773819921, 0.1340471279644933, 1.303912718691454]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.3453927927266885, 0.03170230241638511, 0.6539127186914535]
          orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      header:
        frame_id: base_link
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7658221339960087, -0.2295239768892113, 0.7539127186914536]
          orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
      id: side_left
      header:
        frame_id: base_link
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.606619072032285, 0.4521316436857054, 0.7539127186914536]
          orientation: [0, 0, 0.1144688960406879, 0.9934268326551413]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
robot_model_name: fetch
name: ""