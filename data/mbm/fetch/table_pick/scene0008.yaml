world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.280876302027181, -0.8741720715782283, 0.7156784956183512]
          orientation: [0, 0, -0.5389297977537755, 0.8423506829658743]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [-0, -0, -0.9653037166520161, 0.2611297275642976]
          position: [0.5279822956121772, -0.6485114379412342, 0.7656784956183511]
      id: Cube
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.7285260445270334, 0.6850181037358027]
          position: [0.5234960679236456, -1.171580318321549, 0.7656784956183511]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - position: [0.1885820851335326, -1.010790317061844, 0.8156784956183512]
          orientation: [0, 0, 0.1393737880446538, 0.9902398432733779]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.4139216893495363, -0.5417027551905637, 0.8156784956183512]
          orientation: [0, 0, -0.1052276908821094, 0.9944481550446053]
      header:
        frame_id: base_link
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.02396381426883809, -0.8444528387216301, 0.8156784956183512]
          orientation: [0, 0, -0.3152177166238647, 0.9490193839571651]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4354174922466453, -0.8995456670022327, 0.8156784956183512]
          orientation: [0, 0, -0.4050612733421649, 0.9142895410308619]
      id: Object5
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.315093837863937, -1.079109840574297, 0.2656784956183512]
          orientation: [0, 0, -0.5389297977537754, 0.8423506829658742]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9378954262964022, -0.2619676507989015, 0.2656784956183512]
          orientation: [0, 0, -0.5389297977537754, 0.8423506829658742]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitive_poses:
        - position: [-0.2283969650451434, -1.791595729090752, 0.2656784956183512]
          orientation: [0, 0, -0.5389297977537754, 0.8423506829658742]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [-0.6055953766126784, -0.9744535393153562, 0.2656784956183512]
          orientation: [0, 0, -0.5389297977537754, 0.8423506829658742]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.5389297977537754, 0.8423506829658742]
          position: [0.3547492306256295, -1.026781689944827, 0.6156784956183511]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      header:
        frame_id: base_link
robot_model_name: fetch
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
    child_frame_id: base_link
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
name: ""
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]