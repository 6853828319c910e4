robot_model_name: fetch
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - position: [0.09081169055484795, 0.8714672405614201, 0.8676952493116391]
          orientation: [0, 0, 0.6958247017213728, 0.7182116571557182]
    - header:
        frame_id: base_link
      id: Cube
      primitive_poses:
        - position: [-0.3404187680133498, 0.7797037771655368, 0.917695249311639]
          orientation: [0, 0, 0.9646676772711714, 0.2634696802826526]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.7915165962461435, 0.6111476727166025]
          position: [0.05384684613148261, 1.405114153647322, 0.917695249311639]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - header:
        frame_id: base_link
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.43345413636961, 0.9011756275355407]
          position: [0.2698630829594326, 1.098652406166032, 0.9676952493116391]
    - primitive_poses:
        - position: [-0.06561244878291028, 0.6969726949230362, 0.9676952493116391]
          orientation: [0, 0, 0.1304054296981391, 0.9914607525793666]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.2496940969013498, 0.6362006708622949, 0.9676952493116391]
          orientation: [0, 0, 0.746339711300765, 0.6655651999131948]
    - header:
        frame_id: base_link
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.7947244590243607, 0.6069703734355056]
          position: [-0.1153287109439677, 1.161125785245108, 0.9676952493116391]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6958247017213727, 0.7182116571557182]
          position: [-0.7729620446831289, 1.589034397977626, 0.417695249311639]
      header:
        frame_id: base_link
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.6958247017213727, 0.7182116571557182]
          position: [-0.8014524167369821, 0.6894854561738833, 0.417695249311639]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.9261859565017183, 1.535219250764792, 0.417695249311639]
          orientation: [0, 0, 0.6958247017213727, 0.7182116571557182]
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6958247017213727, 0.7182116571557182]
          position: [0.8976955844478651, 0.6356703089610495, 0.417695249311639]
    - primitive_poses:
        - position: [0.0623667698823681, 1.112352353469338, 0.767695249311639]
          orientation: [0, 0, 0.6958247017213727, 0.7182116571557182]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      header:
        frame_id: base_link
      id: table_top
name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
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