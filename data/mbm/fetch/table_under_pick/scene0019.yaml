robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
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
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
          position: [0.2697041521757598, 0.7847709553730599, 0.7859742234610531]
      id: Can1
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [-0.1549751714173715, 0.7338751896159601, 0.835974223461053]
          orientation: [0, 0, 0.3749757906947409, 0.927034603665286]
      header:
        frame_id: base_link
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.3985716662854294, 1.281356348684136, 0.835974223461053]
          orientation: [0, 0, -0.01327401071919363, 0.9999118964385947]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - header:
        frame_id: base_link
      id: Object2
      primitive_poses:
        - position: [0.5833429813617144, 0.8366412019861709, 0.885974223461053]
          orientation: [0, 0, -0.01318593807607585, 0.9999130617393964]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.04858179704498122, 0.7099710816663222, 0.885974223461053]
          orientation: [0, 0, 0.8390396197748555, 0.5440703230723637]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.8050584827244563, 0.5931954478866106]
          position: [0.499440742966108, 0.4232984378572471, 0.885974223461053]
    - primitive_poses:
        - position: [0.05833900337311482, 0.9490799987279233, 0.885974223461053]
          orientation: [0, 0, 0.8969019746885692, 0.4422294063037251]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
          position: [-0.3971758894389236, 1.59748224729591, 0.335974223461053]
      id: table_leg_left_back
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.6016548015899038, 0.7210186858824582, 0.335974223461053]
          orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.25836639323093, 1.211244302121836, 0.335974223461053]
          orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
    - primitive_poses:
        - orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
          position: [1.05388748107995, 0.3347807407083846, 0.335974223461053]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.6216112968411743, 0.7833258553369942]
          position: [0.3283557958205131, 0.9661314940021474, 0.685974223461053]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]