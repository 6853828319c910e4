world:
  collision_objects:
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.1615794481591187, 0.9868597073204451]
          position: [0.7532988147089101, 0.272997736431652, 0.8661458304985448]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.3698607000925853, 0.9290872200859415]
          position: [0.4789958203559001, 0.5701973136323275, 0.9161458304985447]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.2551157683276827, 0.9669105153790479]
          position: [1.145501290465497, 0.4316145236443814, 0.9161458304985447]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.059656072800839, 0.2459036503355087, 0.9661458304985447]
          orientation: [0, 0, 0.7320136643051331, 0.6812899494859525]
    - id: Object3
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.5404138438264212, 0.8413993566676603]
          position: [0.4816394805197859, 0.3073912824804975, 0.9661458304985447]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5704260146263037, -0.03498884212945103, 0.9661458304985447]
          orientation: [0, 0, 0.3064655591977172, 0.9518817473959833]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.7855895573159224, 0.5500827074905704, 0.9661458304985447]
          orientation: [0, 0, -0.1103929879153749, 0.9938880159349522]
      header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.108700755534045, 1.280806334205721, 0.4161458304985447]
          orientation: [0, 0, 0.1615794481591188, 0.9868597073204451]
    - primitive_poses:
        - position: [0.2556950080553752, 0.9937850897509686, 0.4161458304985447]
          orientation: [0, 0, 0.1615794481591188, 0.9868597073204451]
      header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.650851995059689, -0.3304267443651006, 0.4161458304985447]
          orientation: [0, 0, 0.1615794481591188, 0.9868597073204451]
      header:
        frame_id: base_link
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.797846247581019, -0.6174479888198532, 0.4161458304985447]
          orientation: [0, 0, 0.1615794481591188, 0.9868597073204451]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.9532735015575323, 0.331679172692934, 0.7661458304985447]
          orientation: [0, 0, 0.1615794481591188, 0.9868597073204451]
      header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
    child_frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
name: ""
robot_model_name: fetch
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