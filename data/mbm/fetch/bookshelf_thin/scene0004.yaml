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
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
          position: [1.05988116057768, -0.2153744455929208, 0.44]
    - id: Can10
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
          position: [0.8257327939718581, -0.02623858655034517, 1.44]
    - primitive_poses:
        - position: [0.6843993880796672, -0.233654942118412, 0.44]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can2
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
          position: [0.7762170826705358, -0.6316707123789671, 0.6899999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
          position: [0.4580538835334954, -0.5658323162913234, 0.6899999999999999]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - id: Can5
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9623097677649619, -0.3585670798973102, 0.9399999999999999]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - primitive_poses:
        - position: [0.7443133067511883, -0.1457272042973347, 0.9399999999999999]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7610575531005143, -0.6539183498408331, 1.19]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.493701944063129, -0.5135163705214565, 1.19]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9403965482539348, -0.3907262152485614, 1.44]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7129711886374792, -1.079664658166729, 0.82]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.276071810424322, -0.2532763174072101, 0.82]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2171381841817678, -0.7418042850946234, 0.82]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7802388059686107, 0.0845840556648956, 0.82]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 0.35]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 0.85]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 0.6]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 1.1]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 1.35]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 1.6]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
    - primitive_poses:
        - position: [0.7466049973030451, -0.4975403012509167, 0.9]
          orientation: [0, 0, -0.294628290597221, 0.9556119350341745]
      header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_model_name: fetch
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]