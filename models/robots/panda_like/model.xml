<!-- A Panda-like 7-DOF arm with a parallel-jaw hand, a hand camera and a stereo rig.
     Kinematics: Franka Emika Panda's published modified (Craig) DH table, as given in
     Franka's control-parameter documentation and used by franka_description and
     the MuJoCo Menagerie model: (a_{i-1}, d_i, alpha_{i-1}) =
       1: (0, 0.333, 0)        2: (0, 0, -pi/2)       3: (0, 0.316, pi/2)
       4: (0.0825, 0, pi/2)    5: (-0.0825, 0.384, -pi/2)
       6: (0, 0, pi/2)         7: (0.088, 0, pi/2)    flange: (0, 0.107, 0).
     Body link_i sits at DH frame i and turns about its z: its pose in its parent is
     Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i), i.e. pos = (a, -d sin(alpha), d cos(alpha)),
     quat = (cos(alpha/2), sin(alpha/2), 0, 0).
     Joint limits (rad), velocity limits (2.175 rad/s joints 1-4, 2.61 rad/s joints 5-7,
     robot.json) and torque limits (87 N m joints 1-4, 12 N m joints 5-7): the published
     Panda limits (Franka's documentation, franka_description's joint limits).
     Inertials of links 1-7 and of the hand and fingers: the published values of the
     MuJoCo Menagerie Panda model (derived from franka_description); armature 0.1 and
     damping 1 as there. Collision geometry: franka_description's capsule collision model
     (cylinder + end spheres per link, radii 0.06 / 0.05 / 0.04 m), as MJCF capsules;
     link 1's starts 7.5 cm above the base (not at it), so that it stays out of the
     table the base stands on (link 0's geoms cover the column below).
     The hand: the Franka Hand's geometry (mounted on the flange turned -pi/4 about z,
     fingers from 0.0584 m, tool centre point 0.1034 m from the flange, 0-0.08 m opening)
     with the force-controlled, equality-coupled fingers and soft-contact finger pads of
     the baxter_like gripper; finger force motors up to 70 N (the Franka Hand's continuous
     grasping force).
     Frames: B = body "base" (link0). The base stands on a stand whose top is at the
     pick-place table's height; its pose in the world (0.25, -0.22, 0.72) is where the
     pick-place cell mounts it (MuJoCo 2.2's <include> cannot move an included body, so
     the package states the mounting; the autonomy stack works in B only).
     E = body "flange"; G = site "tcp" (x along the hand's x, fingers close along G y,
     approach along G z); optical frames = sites *_optical (z forward, x right, y down).
     The stereo rig (body "stereo_rig") is a rigid mast fixed to the base: the stack
     evaluates the reference camera's optical frame through the robot's own description,
     as for a head camera. The rig and the stand are visual only; the rig's cross bar is
     above the arm's workspace of the pick-place task. -->
<mujoco model="panda_like">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <joint type="hinge" axis="0 0 1" damping="1.0" armature="0.1" limited="true"/>
    <geom contype="2" conaffinity="1" rgba="0.92 0.92 0.93 1" condim="3" friction="0.8 0.005 0.0001"/>
    <default class="finger">
      <geom condim="4" friction="1.5 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.2 1"/>
    </default>
    <default class="rig">
      <geom contype="0" conaffinity="0" rgba="0.25 0.25 0.27 1"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0.25 -0.22 0.72">
      <inertial mass="0.629769" pos="-0.041018 -0.00014 0.049974"
                fullinertia="0.00315 0.00388 0.004285 8.2904e-7 0.00015 8.2299e-6"/>
      <geom name="stand" class="rig" type="box" size="0.12 0.12 0.36" pos="-0.05 0 -0.36" rgba="0.3 0.3 0.3 1"/>
      <geom name="link0_geom" type="capsule" size="0.09" fromto="-0.09 0 0.06 -0.06 0 0.06"/>
      <geom name="link0_foot" type="cylinder" size="0.09 0.015" pos="-0.075 0 0.06" quat="0.70710678 0 0.70710678 0"/>
      <body name="stereo_rig" pos="0 0 0">
        <!-- Mast behind the arm, beam forward, cross bar carrying the two cameras
             0.31 m apart at (0.22, +-0.155, 0.85) in B; both look at (0.45, 0, 0) in B,
             the centre of the pick-place workspace on the table top, image x to the
             robot's right. Their view of the items stays clear of the arm at home_q. -->
        <geom name="rig_mast" class="rig" type="capsule" size="0.02" fromto="-0.20 0 0.0 -0.20 0 0.95"/>
        <geom name="rig_beam" class="rig" type="capsule" size="0.02" fromto="-0.20 0 0.95 0.22 0 0.95"/>
        <geom name="rig_bar" class="rig" type="capsule" size="0.015" fromto="0.22 -0.20 0.92 0.22 0.20 0.92"/>
        <geom name="rig_hanger" class="rig" type="capsule" size="0.01" fromto="0.22 0 0.95 0.22 0 0.92"/>
        <geom name="rig_left_housing" class="rig" type="box" size="0.02 0.045 0.02" pos="0.22 0.155 0.88"/>
        <geom name="rig_right_housing" class="rig" type="box" size="0.02 0.045 0.02" pos="0.22 -0.155 0.88"/>
        <site name="rig_left_optical" pos="0.22 0.155 0.85" xyaxes="-0.558853 -0.829266 0 -0.788359 0.531286 -0.310202" size="0.004"/>
        <camera name="rig_left_camera" pos="0.22 0.155 0.85" xyaxes="-0.558853 -0.829266 0 0.788359 -0.531286 0.310202" fovy="50"/>
        <site name="rig_right_optical" pos="0.22 -0.155 0.85" xyaxes="0.558853 -0.829266 0 -0.788359 -0.531286 -0.310202" size="0.004"/>
        <camera name="rig_right_camera" pos="0.22 -0.155 0.85" xyaxes="0.558853 -0.829266 0 0.788359 0.531286 0.310202" fovy="50"/>
      </body>
      <body name="link1" pos="0 0 0.333">
        <inertial mass="4.970684" pos="0.003875 0.002081 -0.04762"
                  fullinertia="0.70337 0.70661 0.0091170 -0.00013900 0.0067720 0.019169"/>
        <joint name="joint1" range="-2.8973 2.8973"/>
        <geom name="link1_geom" type="capsule" size="0.06" fromto="0 0 -0.258 0 0 -0.05"/>
        <body name="link2" pos="0 0 0" quat="0.70710678 -0.70710678 0 0">
          <inertial mass="0.646926" pos="-0.003141 -0.02872 0.003495"
                    fullinertia="0.0079620 2.8110e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
          <joint name="joint2" range="-1.7628 1.7628"/>
          <geom name="link2_geom" type="capsule" size="0.06" fromto="0 0 0 0 -0.12 0"/>
          <body name="link3" pos="0 -0.316 0" quat="0.70710678 0.70710678 0 0">
            <inertial mass="3.228604" pos="2.7518e-2 3.9252e-2 -6.6502e-2"
                      fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
            <joint name="joint3" range="-2.8973 2.8973"/>
            <geom name="link3_geom" type="capsule" size="0.06" fromto="0 0 -0.22 0 0 -0.07"/>
            <body name="link4" pos="0.0825 0 0" quat="0.70710678 0.70710678 0 0">
              <inertial mass="3.587895" pos="-5.317e-2 1.04419e-1 2.7454e-2"
                        fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
              <joint name="joint4" range="-3.0718 -0.0698"/>
              <geom name="link4_geom" type="capsule" size="0.06" fromto="0 0 0 0 0.12 0"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="0.70710678 -0.70710678 0 0">
                <inertial mass="1.225946" pos="-1.1953e-2 4.1065e-2 -3.8437e-2"
                          fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                <joint name="joint5" range="-2.8973 2.8973"/>
                <geom name="link5_geom" type="capsule" size="0.06" fromto="0 0 -0.31 0 0 -0.21"/>
                <geom name="link5_forearm" type="capsule" size="0.025" fromto="0 0.08 -0.20 0 0.08 -0.06"/>
                <body name="link6" pos="0 0 0" quat="0.70710678 0.70710678 0 0">
                  <inertial mass="1.666555" pos="6.0149e-2 -1.4117e-2 -1.0517e-2"
                            fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                  <joint name="joint6" range="-0.0175 3.7525"/>
                  <geom name="link6_geom" type="capsule" size="0.05" fromto="0 0 0.01 0 0 -0.07"/>
                  <body name="link7" pos="0.088 0 0" quat="0.70710678 0.70710678 0 0">
                    <inertial mass="0.735522" pos="1.0517e-2 -4.252e-3 6.1597e-2"
                              fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                    <joint name="joint7" range="-2.8973 2.8973"/>
                    <geom name="link7_geom" type="capsule" size="0.04" fromto="0 0 0.08 0 0 -0.06"/>
                    <body name="flange" pos="0 0 0.107">
                      <!-- Frame E (DH flange frame). The hand is turned -pi/4 about E z, as on the Panda. -->
                      <body name="hand" quat="0.9238795325112867 0 0 -0.3826834323650898">
                        <inertial mass="0.73" pos="-0.01 0 0.03" diaginertia="0.001 0.0025 0.0017"/>
                        <geom name="hand_geom" type="capsule" size="0.04" fromto="0 -0.05 0.04 0 0.05 0.04"/>
                        <geom name="hand_camera_bracket" type="box" size="0.015 0.02 0.015" pos="0.05 0 0.02" rgba="0.2 0.2 0.2 1"/>
                        <site name="tcp" pos="0 0 0.1034" size="0.005" rgba="1 1 0 0.5"/>
                        <!-- Hand camera on a bracket at hand x = 0.055 m, looking along the approach axis
                             (optical frame: z = hand z, x = hand x = G x, y = hand y). -->
                        <site name="hand_camera_optical" pos="0.055 0 0.035" size="0.004"/>
                        <camera name="hand_camera" pos="0.055 0 0.035" quat="0 1 0 0" fovy="60"/>
                        <body name="left_finger" pos="0 0 0.0584">
                          <inertial mass="0.015" pos="0 0.009 0.027" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                          <joint name="finger_left_joint" type="slide" axis="0 1 0" range="0 0.04" damping="2" armature="0.01" solreflimit="0.002 1"/>
                          <geom name="finger_left_pad" class="finger" type="box" size="0.0105 0.009 0.027" pos="0 0.009 0.027"/>
                        </body>
                        <body name="right_finger" pos="0 0 0.0584">
                          <inertial mass="0.015" pos="0 -0.009 0.027" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                          <joint name="finger_right_joint" type="slide" axis="0 -1 0" range="0 0.04" damping="2" armature="0.01" solreflimit="0.002 1"/>
                          <geom name="finger_right_pad" class="finger" type="box" size="0.0105 0.009 0.027" pos="0 -0.009 0.027"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <!-- The two fingers are one mechanism (as in the Franka Hand): they move together,
         so the held object cannot drift along the closing axis. -->
    <joint name="finger_coupling" joint1="finger_left_joint" joint2="finger_right_joint"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <!-- Arm: joint torque motors, N m. -->
    <motor name="joint1_motor" joint="joint1" ctrlrange="-87 87"/>
    <motor name="joint2_motor" joint="joint2" ctrlrange="-87 87"/>
    <motor name="joint3_motor" joint="joint3" ctrlrange="-87 87"/>
    <motor name="joint4_motor" joint="joint4" ctrlrange="-87 87"/>
    <motor name="joint5_motor" joint="joint5" ctrlrange="-12 12"/>
    <motor name="joint6_motor" joint="joint6" ctrlrange="-12 12"/>
    <motor name="joint7_motor" joint="joint7" ctrlrange="-12 12"/>
    <!-- Hand: finger force along each finger's opening axis, N. -->
    <motor name="finger_left_motor" joint="finger_left_joint" ctrlrange="-70 70"/>
    <motor name="finger_right_motor" joint="finger_right_joint" ctrlrange="-70 70"/>
  </actuator>
</mujoco>
