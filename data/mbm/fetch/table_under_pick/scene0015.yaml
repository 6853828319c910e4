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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7647139043065341, -0.0602000688296037, 0.7341095441993074]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.8229728302199583, 0.2707219886891145, 0.7841095441993073]
          orientation: [0, 0, 0.003043924105266933, 0.9999953672522895]
    - primitive_poses:
        - position: [1.351517936808593, -0.1876369878721451, 0.7841095441993073]
          orientation: [0, 0, -0.4669668908410592, 0.8842748005333152]
      header:
        frame_id: base_link
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [1.013877420317151, -0.408965773129949, 0.8341095441993074]
          orientation: [0, 0, 0.007435259642733288, 0.9999723580749846]
      header:
        frame_id: base_link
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
        - position: [0.5653794815921951, 0.2378493218819977, 0.8341095441993074]
          orientation: [0, 0, -0.2159438684492709, 0.9764057792122925]
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.3818447874411325, 0.9242264648364255]
          position: [0.4506560352179568, -0.2203123224950126, 0.8341095441993074]
    - header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.3538919252814852, 0.9352863225882028]
          position: [0.9861007762831905, 0.131675618543617, 0.8341095441993074]
    - header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.581572118862862, 0.6407682583662825, 0.2841095441993073]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6977116876856192, 0.8104465958144623, 0.2841095441993073]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
    - primitive_poses:
        - position: [1.261068592571856, -1.028745889412954, 0.2841095441993073]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
      header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.3772081613946129, -0.8590675519647742, 0.2841095441993073]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
    - header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.9793901401287376, -0.1091496467992459, 0.6341095441993073]
          orientation: [0, 0, -0.0946912198873474, 0.995506691527609]
name: ""
robot_model_name: fetch