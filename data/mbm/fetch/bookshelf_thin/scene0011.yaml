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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.4223723290696342, 1.162535271319371, 0.44]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3807139179829617, 0.7929256433690731, 1.44]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      header:
        frame_id: base_link
      id: Can10
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.2740002930580014, 0.8912927058713809, 0.44]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8994966613475996, 0.7227290230772984, 0.6899999999999999]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can4
      primitive_poses:
        - position: [0.6179702267566601, 0.5742262395148758, 0.6899999999999999]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
    - primitive_poses:
        - position: [0.4158036715864943, 1.16859016395051, 0.9399999999999999]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      header:
        frame_id: base_link
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      id: Can6
      primitive_poses:
        - position: [0.2113012526155363, 0.9490877665712271, 0.9399999999999999]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9507562754052868, 0.6754786587175238, 1.19]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      id: Can7
      header:
        frame_id: base_link
    - id: Can8
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5967413926011303, 0.5937946691104081, 1.19]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4370172373712515, 1.14903580851639, 1.44]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitive_poses:
        - position: [1.203680801805104, 0.7143430161171849, 0.82]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.4684042433788108, 1.392110219977615, 0.82]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      id: leg_br
    - header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.7970204794888462, 0.2731770810614086, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.06174392106255283, 0.9509442849218386, 0.82]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.6327123614338286, 0.8326436505195116, 0.35]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      id: shelf_bottom
    - primitive_poses:
        - position: [0.6327123614338286, 0.8326436505195116, 0.85]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
      header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.6327123614338286, 0.8326436505195116, 0.6]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.6327123614338286, 0.8326436505195116, 1.1]
    - primitive_poses:
        - orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
          position: [0.6327123614338286, 0.8326436505195116, 1.35]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6327123614338286, 0.8326436505195116, 1.6]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6327123614338286, 0.8326436505195116, 0.9]
          orientation: [0, 0, 0.4013930717760149, 0.9159058914158239]
robot_model_name: fetch
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]