world:
  collision_objects:
    - primitive_poses:
        - position: [0.3254235062955113, -0.803278682385874, 0.7037264043287498]
          orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5822506048585194, -0.5880480707862816, 0.7537264043287497]
          orientation: [0, 0, 0.09697024844688445, 0.9952872805959844]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      header:
        frame_id: base_link
      id: Object1
      primitive_poses:
        - orientation: [-0, -0, -0.9403147332149225, 0.3403060424073441]
          position: [0.5389993601383827, -1.193306324613361, 0.7537264043287497]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      header:
        frame_id: base_link
      id: Object2
      primitive_poses:
        - orientation: [-0, -0, -0.8931916554244328, 0.4496761798007107]
          position: [0.1804918959837323, -1.181367273238277, 0.8037264043287498]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.9365196398376394, 0.3506151226036578]
          position: [0.4226238212469056, -0.6223423721003158, 0.8037264043287498]
      header:
        frame_id: base_link
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.07106935527223157, -0.7917554568798104, 0.8037264043287498]
          orientation: [-0, -0, -0.9067112268865569, 0.4217520018184557]
      header:
        frame_id: base_link
      id: Object4
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1888575007823564, 0.9820045032474353]
          position: [0.5627095162280931, -0.8582974668711524, 0.8037264043287498]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
          position: [1.356521791906937, -1.094741174497208, 0.2537264043287497]
      id: table_leg_left_back
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.018040537132624, -0.2608164535742665, 0.2537264043287497]
          orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
      id: table_leg_left_front
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
          position: [-0.2186693476141746, -1.734094655737579, 0.2537264043287497]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.5571506023884883, -0.900169934814637, 0.2537264043287497]
          orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
    - primitive_poses:
        - position: [0.3996855947592244, -0.9974555546559226, 0.6037264043287497]
          orientation: [0, 0, -0.5585291921276045, 0.829484865167102]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
name: ""
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_model_name: fetch