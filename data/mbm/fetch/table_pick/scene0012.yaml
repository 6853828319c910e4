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
name: ""
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
          position: [0.9345029511098896, 0.06732114619527485, 0.8105357722390374]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8230217505035664, 0.3495894369541747, 0.8605357722390373]
          orientation: [0, 0, -0.4800855687503306, 0.8772216633654641]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.3015930849891644, 0.9534367368036113]
          position: [1.326684280742543, 0.1392848481676897, 0.8605357722390373]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3635896957646182, 0.9315591946483017]
          position: [1.160122769367619, -0.1618964848961758, 0.9105357722390374]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.6204720323717556, 0.7842285744886265]
          position: [0.6915022008040754, 0.1816372406278127, 0.9105357722390374]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8069929902957012, -0.1845474617604583, 0.9105357722390374]
          orientation: [0, 0, -0.07390581887259409, 0.9972652254725276]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2977769043193127, 0.9546354881597514]
          position: [1.158784334617346, 0.3600534742633971, 0.9105357722390374]
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
          position: [1.429395737374406, 0.9854274221660591, 0.3605357722390373]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.5399971002203869, 0.8476955659069719, 0.3605357722390373]
          orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
          position: [1.689555910308237, -0.6945477813470877, 0.3605357722390373]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitive_poses:
        - position: [0.8001572731542181, -0.8322796376061748, 0.3605357722390373]
          orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.07674402925013162, 0.9970508281800156]
          position: [1.114776505264312, 0.07657389227994214, 0.7105357722390373]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]