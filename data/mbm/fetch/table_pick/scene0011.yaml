world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.2770473571488228, 0.9608562649516589]
          position: [0.7321081624481207, 0.499426127369644, 0.8774772900259463]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5215112633658135, 0.7612789779468917, 0.9274772900259463]
          orientation: [0, 0, 0.1800246913624135, 0.9836620916248973]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.2662044208209309, 0.9639165971884667]
          position: [1.112320860741681, 0.7085769830591279, 0.9274772900259463]
      id: Object1
    - primitive_poses:
        - position: [0.9507284505876636, 0.4634320243223061, 0.9774772900259463]
          orientation: [0, 0, 0.002790045598124304, 0.9999961078152056]
      header:
        frame_id: base_link
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4773701265508358, 0.5532781786763585, 0.9774772900259463]
          orientation: [0, 0, -0.3674815223421262, 0.9300308224661769]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.0785610360937061, 0.9969093056080294]
          position: [0.6849840964958591, 0.2015873117925852, 0.9774772900259463]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      id: Object4
    - id: Object5
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.85174685445331, 0.7234835025731723, 0.9774772900259463]
          orientation: [0, 0, 0.02002229279880319, 0.9997995338021912]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8450205348450989, 1.556870447177061, 0.4274772900259463]
          orientation: [0, 0, 0.2770473571488229, 0.9608562649516589]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.08317996343076442, 1.077705607328518, 0.4274772900259463]
          orientation: [0, 0, 0.2770473571488229, 0.9608562649516589]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [1.750109676781236, 0.1178382567277627, 0.4274772900259463]
          orientation: [0, 0, 0.2770473571488229, 0.9608562649516589]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2770473571488229, 0.9608562649516589]
          position: [0.9882691053669016, -0.3613265831207806, 0.4274772900259463]
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.9166448201060003, 0.5977719320281403, 0.7774772900259462]
          orientation: [0, 0, 0.2770473571488229, 0.9608562649516589]
      header:
        frame_id: base_link
      id: table_top
robot_model_name: fetch
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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