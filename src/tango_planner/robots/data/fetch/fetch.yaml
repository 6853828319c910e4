# The Fetch of VAMP's MotionBenchMaker problems: torso lift (prismatic, m) + the 7-joint arm.
# `tango build fetch.yaml -o fetch.tmap` (docs/robots.md, "A robot file").
format: tango-robot
name: fetch
urdf: fetch.urdf
srdf: fetch.srdf
tcp: gripper_link
package_dirs: [.]
joints: [torso_lift_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint,
         elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint]
limits:
  velocity: {values: [0.1, 1.256, 1.454, 1.571, 1.521, 1.571, 2.268, 2.268],
             source: "fetch.urdf (VAMP resources/fetch; torso m/s, arm rad/s)"}
  acceleration: {values: [0.5, 10, 10, 10, 10, 10, 10, 10],
                 source: "our choice (the URDF has none): the project default 10 rad/s² for the arm, 0.5 m/s² for the torso lift"}
