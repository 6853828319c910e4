robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    - primitive_poses:
        - position: [0.9313455407730631, 0.5187885780848307, 0.44]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.5978648544892223, 0.5526328963619287, 1.44]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.5770534944995632, 0.6077203700756371, 0.44]
    - primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [1.01806464561045, 0.2892439250405507, 0.6899999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.7483762952549345, 0.1542305314557714, 0.6899999999999999]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.9413600126587021, 0.492280365405269, 0.9399999999999999]
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.6033782196198568, 0.5380390708330436, 0.9399999999999999]
      id: Can6
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [1.076589978570726, 0.1343279203855357, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.8468812952343339, -0.1065112749293143, 1.19]
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.9619280606292373, 0.4378369363125931, 1.44]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [1.350194828258802, -0.02398426109409663, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      header:
        frame_id: base_link
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.9967862855176413, 0.9114848201253574, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
          position: [0.7889133795271293, -0.236029386738793, 0.82]
      id: leg_fl
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.4355048367859689, 0.6994396944806609, 0.82]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
      id: leg_fr
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 0.35]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
    - id: shelf_middle
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 0.85]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 0.6]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
      id: shelf_middle_bottom
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 1.1]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 1.35]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 1.6]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8928498325223853, 0.3377277166932822, 0.9]
          orientation: [0, 0, 0.1796258873054578, 0.9837349951128743]
robot_model_name: fetch