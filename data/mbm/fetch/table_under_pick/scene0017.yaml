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
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.4466683177980149, 0.8946996221500777]
          position: [0.4051504179289711, -0.7711375867753972, 0.8648398572534921]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - position: [0.6950472382146724, -0.5560026928461897, 0.9148398572534919]
          orientation: [0, 0, -0.3552707870794843, 0.9347634288139026]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.2720618141371099, 0.9622797770339065]
          position: [0.7685530657901148, -1.262925035588414, 0.9148398572534919]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2798919890448049, -1.03245174283731, 0.964839857253492]
          orientation: [0, 0, -0.829467880368647, 0.5585544158242276]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.4461341948577692, -0.4433777210872335, 0.964839857253492]
          orientation: [-0, -0, -0.8763368712514975, 0.4816987524222338]
    - primitive_poses:
        - orientation: [0, 0, -0.01018609174982818, 0.9999481204216868]
          position: [0.1740419123463214, -0.7538504051559469, 0.964839857253492]
      header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.7996344073167876, -0.8353825611154397, 0.964839857253492]
          orientation: [0, 0, -0.479772637460936, 0.8773928517738092]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4466683177980148, 0.8946996221500777]
          position: [1.495261486874942, -0.7799978102960448, 0.414839857253492]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitive_poses:
        - position: [0.9543841418990564, -0.06065665500751435, 0.414839857253492]
          orientation: [0, 0, -0.4466683177980148, 0.8946996221500777]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1365059713299398, -1.801655017472717, 0.414839857253492]
          orientation: [0, 0, -0.4466683177980148, 0.8946996221500777]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      id: table_leg_right_front
      primitive_poses:
        - position: [-0.4043713736459452, -1.082313862184186, 0.414839857253492]
          orientation: [0, 0, -0.4466683177980148, 0.8946996221500777]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4466683177980148, 0.8946996221500777]
          position: [0.5454450566144982, -0.9311558362401156, 0.764839857253492]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
robot_model_name: fetch
name: ""