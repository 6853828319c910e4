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
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
name: ""
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.9565594424305203, 0.1710151975946945, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7574733395539971, 0.1514861158063266, 1.38]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.5572214488333739, 0.1417749759582992, 1.38]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.9787603541684309, -0.01595472456437347, 0.78]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.7185786842540525, 0.4790461169308043, 0.78]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.5952027626109412, -0.1780931161419228, 0.78]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
          position: [0.9806052702912461, -0.03149209654012627, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can8
      primitive_poses:
        - position: [0.7516491765709994, 0.2005356013602607, 1.08]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5793242906451339, -0.04436902847833507, 1.08]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.053743187011428, 0.2006491665860842, 0.7]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.053743187011428, 0.2006491665860842, 1]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
    - primitive_poses:
        - position: [1.053743187011428, 0.2006491665860842, 1.3]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      header:
        frame_id: base_link
      id: shelf_middle_top
    - primitive_poses:
        - position: [1.053743187011428, 0.2006491665860842, 1.6]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.112699297201888, -0.2958628444178898, 0.82]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
      header:
        frame_id: base_link
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - header:
        frame_id: base_link
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9947870768209678, 0.6971611775900581, 0.82]
          orientation: [0, 0, 0.05905919908046548, 0.9982544820855922]
robot_model_name: fetch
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