robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9019308554841047, 0.2696973266918245, 0.8845957908646389]
          orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3391355784506104, 0.9407375082502929]
          position: [0.5664584032035164, 0.6492740183832011, 0.9345957908646388]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.06580286353482109, 0.9978326428568157]
          position: [1.29134459352052, 0.3660615462222854, 0.9345957908646388]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5009940408460646, 0.8654507328766506]
          position: [1.027238782144364, 0.1464118423011993, 0.9845957908646389]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.4073451962550099, 0.9132742693670765]
          position: [0.658695377275335, 0.4059135218737693, 0.9845957908646389]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8177959842845489, -0.06994996171486298, 0.9845957908646389]
          orientation: [0, 0, 0.2459278755655011, 0.9692881305472792]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.7857318082046582, 0.6185673169311794]
          position: [1.081093087357809, 0.4277171056380497, 0.9845957908646389]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
          position: [1.258368446780758, 1.259199003284754, 0.4345957908646388]
      header:
        frame_id: base_link
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.3967722983160136, 0.9990988745829048, 0.4345957908646388]
          orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.74966868988425, -0.3682603882597635, 0.4345957908646388]
          orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
      id: table_leg_right_back
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
          position: [0.8880725414195056, -0.6283605169616122, 0.4345957908646388]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.073220494100132, 0.3154192431615707, 0.7845957908646388]
          orientation: [0, 0, 0.14606667338973, 0.9892747479466247]
      id: table_top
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