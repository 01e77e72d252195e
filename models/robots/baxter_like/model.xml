<!-- A Baxter-like two-arm robot. Arms follow the DH table of paper 002 (Table 1):
     body r_linkI sits at DH frame I-1 and rotates about its z; a child's pose is
     Rz(theta_offset) Tz(d) Tx(a) Rx(alpha) of its parent's row. Joint limits are
     Baxter's; torque limits 50 N m (shoulder, elbow) and 15 N m (wrist). Link
     masses are lighter than Baxter's (no S1 gravity spring is modelled).
     The autonomy stack reads this file as the robot's own description (bodies,
     joints, inertials, sites, actuators); the sim loads it as part of a scene.
     Frame names: B = body "base"; E = r_flange; G = site r_grip;
     optical camera frames = sites *_camera_optical (z forward, x right, y down). -->
<mujoco model="baxter_like">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <joint type="hinge" axis="0 0 1" damping="1.0" armature="0.05" limited="true"/>
    <geom contype="2" conaffinity="1" rgba="0.42 0.43 0.46 1" condim="3" friction="0.8 0.005 0.0001"/>
    <default class="finger">
      <geom condim="4" friction="1.5 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0">
      <geom name="pedestal" type="cylinder" size="0.12 0.45" pos="0 0 0.45" rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
      <geom name="torso" type="box" size="0.12 0.2 0.2" pos="-0.05 0 0.8" rgba="0.6 0.1 0.1 1" contype="0" conaffinity="0"/>
      <body name="head" pos="0.10 0 1.45">
        <geom name="head_geom" type="box" size="0.03 0.12 0.09" pos="-0.03 0 0" rgba="0.15 0.15 0.15 1" contype="0" conaffinity="0"/>
        <!-- Looks at the workspace centre (0.70, -0.22, 0.72) in B. -->
        <site name="head_camera_optical" pos="0.05 0 0.05" xyaxes="-0.37139 -0.92847 0 -0.73940 0.29576 -0.60480" size="0.004"/>
        <camera name="head_camera" pos="0.05 0 0.05" xyaxes="-0.37139 -0.92847 0 0.73940 -0.29576 0.60480" fovy="50"/>
      </body>
      <body name="right_arm_mount" pos="0.064 -0.259 1.0" quat="0.92387953 0 0 -0.38268343">
        <body name="r_link1" pos="0 0 0" quat="1 0 0 0">
          <inertial pos="0.0345 0 0.135175" mass="3.0" diaginertia="0.02134 0.02134 0.00375"/>
          <joint name="r_s0" range="-1.7016 1.7016"/>
          <geom name="r_link1_geom" type="capsule" size="0.06" fromto="0 0 0 0.069 0 0.27035"/>
          <body name="r_link2" pos="0.069 0 0.27035" quat="0.70710678 -0.70710678 0 0">
            <inertial pos="0 0 0" mass="2.0" diaginertia="0.004 0.004 0.0025"/>
            <joint name="r_s1" range="-2.147 1.047"/>
            <geom name="r_link2_geom" type="sphere" size="0.06"/>
            <body name="r_link3" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
              <inertial pos="0.0345 0 0.182175" mass="2.5" diaginertia="0.03021 0.03021 0.003125"/>
              <joint name="r_e0" range="-3.0541 3.0541"/>
              <geom name="r_link3_geom" type="capsule" size="0.05" fromto="0 0 0 0.069 0 0.36435"/>
              <body name="r_link4" pos="0.069 0 0.36435" quat="0.70710678 -0.70710678 0 0">
                <inertial pos="0 0 0" mass="1.2" diaginertia="0.004 0.004 0.002"/>
                <joint name="r_e1" range="-0.05 2.618"/>
                <geom name="r_link4_geom" type="sphere" size="0.05"/>
                <body name="r_link5" pos="0 0 0" quat="0.70710678 0.70710678 0 0">
                  <inertial pos="0.005 0 0.187145" mass="1.3" diaginertia="0.016 0.016 0.002"/>
                  <joint name="r_w0" range="-3.059 3.059"/>
                  <geom name="r_link5_geom" type="capsule" size="0.042" fromto="0 0 0 0.01 0 0.37429"/>
                  <body name="r_link6" pos="0.01 0 0.37429" quat="0.70710678 -0.70710678 0 0">
                    <inertial pos="0 0 0" mass="0.9" diaginertia="0.004 0.004 0.002"/>
                    <joint name="r_w1" range="-1.5707 2.094"/>
                    <geom name="r_link6_geom" type="sphere" size="0.042"/>
                    <body name="r_link7" pos="0 0 0" quat="0.70710678 0.70710678 0 0">
                      <inertial pos="0 0 0.15" mass="0.5" diaginertia="0.006797 0.006797 0.002"/>
                      <joint name="r_w2" range="-3.059 3.059"/>
                      <geom name="r_link7_geom" type="capsule" size="0.042" fromto="0 0 0 0 0 0.34"/>

                      <body name="r_flange" pos="0 0 0.3945">
                        <!-- Frame E (DH frame 7). Parallel-jaw gripper: jaws close along E y; approach along E z. -->
                        <inertial pos="0 0 0.02" mass="0.4" diaginertia="0.0006 0.0004 0.0006"/>
                        <geom name="r_palm_geom" type="box" size="0.03 0.065 0.015" pos="0 0 0.015" rgba="0.25 0.25 0.28 1"/>
                        <site name="r_grip" pos="0 0 0.09" size="0.005" rgba="1 1 0 0.5"/>
                        <site name="right_hand_camera_optical" pos="0.045 0 0.01" size="0.004"/>
                        <camera name="right_hand_camera" pos="0.045 0 0.01" quat="0 1 0 0" fovy="60"/>
                        <body name="r_finger_left" pos="0 0 0.03">
                          <inertial pos="0 0.013 0.05" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                          <joint name="r_finger_left_joint" type="slide" axis="0 1 0" range="0 0.045" damping="2" armature="0.01" solreflimit="0.002 1"/>
                          <geom name="r_finger_left_pad" class="finger" type="box" size="0.012 0.008 0.04" pos="0 0.013 0.05"/>
                        </body>
                        <body name="r_finger_right" pos="0 0 0.03">
                          <inertial pos="0 -0.013 0.05" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                          <joint name="r_finger_right_joint" type="slide" axis="0 -1 0" range="0 0.045" damping="2" armature="0.01" solreflimit="0.002 1"/>
                          <geom name="r_finger_right_pad" class="finger" type="box" size="0.012 0.008 0.04" pos="0 -0.013 0.05"/>
                        </body>
                      </body>
                    </body></body></body></body></body></body></body>
      </body>
      <body name="left_arm_mount" pos="0.064 0.259 1.0" quat="0.92387953 0 0 0.38268343">
        <body name="l_link1" pos="0 0 0" quat="1 0 0 0">
          <inertial pos="0.0345 0 0.135175" mass="3.0" diaginertia="0.02134 0.02134 0.00375"/>
          <joint name="l_s0" range="-1.7016 1.7016"/>
          <geom name="l_link1_geom" type="capsule" size="0.06" fromto="0 0 0 0.069 0 0.27035"/>
          <body name="l_link2" pos="0.069 0 0.27035" quat="0.70710678 -0.70710678 0 0">
            <inertial pos="0 0 0" mass="2.0" diaginertia="0.004 0.004 0.0025"/>
            <joint name="l_s1" range="-2.147 1.047"/>
            <geom name="l_link2_geom" type="sphere" size="0.06"/>
            <body name="l_link3" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
              <inertial pos="0.0345 0 0.182175" mass="2.5" diaginertia="0.03021 0.03021 0.003125"/>
              <joint name="l_e0" range="-3.0541 3.0541"/>
              <geom name="l_link3_geom" type="capsule" size="0.05" fromto="0 0 0 0.069 0 0.36435"/>
              <body name="l_link4" pos="0.069 0 0.36435" quat="0.70710678 -0.70710678 0 0">
                <inertial pos="0 0 0" mass="1.2" diaginertia="0.004 0.004 0.002"/>
                <joint name="l_e1" range="-0.05 2.618"/>
                <geom name="l_link4_geom" type="sphere" size="0.05"/>
                <body name="l_link5" pos="0 0 0" quat="0.70710678 0.70710678 0 0">
                  <inertial pos="0.005 0 0.187145" mass="1.3" diaginertia="0.016 0.016 0.002"/>
                  <joint name="l_w0" range="-3.059 3.059"/>
                  <geom name="l_link5_geom" type="capsule" size="0.042" fromto="0 0 0 0.01 0 0.37429"/>
                  <body name="l_link6" pos="0.01 0 0.37429" quat="0.70710678 -0.70710678 0 0">
                    <inertial pos="0 0 0" mass="0.9" diaginertia="0.004 0.004 0.002"/>
                    <joint name="l_w1" range="-1.5707 2.094"/>
                    <geom name="l_link6_geom" type="sphere" size="0.042"/>
                    <body name="l_link7" pos="0 0 0" quat="0.70710678 0.70710678 0 0">
                      <inertial pos="0 0 0.15" mass="0.5" diaginertia="0.006797 0.006797 0.002"/>
                      <joint name="l_w2" range="-3.059 3.059"/>
                      <geom name="l_link7_geom" type="capsule" size="0.042" fromto="0 0 0 0 0 0.34"/>

                      <body name="l_flange" pos="0 0 0.3945">
                        <inertial pos="0 0 0.02" mass="0.4" diaginertia="0.0006 0.0004 0.0006"/>
                        <geom name="l_palm_geom" type="box" size="0.03 0.04 0.015" pos="0 0 0.015" rgba="0.25 0.25 0.28 1"/>
                        <!-- left_hand_camera mount: pose relative to the flange set so that, at the
                             left arm hold configuration of the scene, the camera looks at the workspace. -->
                        <camera name="left_hand_camera" pos="0.00005 0.00009 0.04013" quat="0.000159 1 -0.000037 0.000089" fovy="50"/>
                        <!-- Derived with MuJoCo FK (mj_kinematics) at the scene's left-arm hold configuration
                             q = (1.524, -0.279, -2.868, 1.709, 0.161, 1.920, -1.294) rad, which was found by
                             damped-least-squares IK so that a camera 4 cm in front of the flange along its z
                             sits at (0.20, 0.30, 1.45) in B and looks at (0.70, -0.22, 0.72), image x to the
                             robot's right; this mount is X_EC = X_WE^-1 X_WC of that camera pose (the small
                             residuals are the IK's rounding). -->
                      </body>
                    </body></body></body></body></body></body></body>
      </body>
    </body>
  </worldbody>
  <equality>
    <!-- The parallel jaws are one mechanism (as on Baxter's electric gripper): the
         fingers move together, so the held object cannot drift along the closing axis. -->
    <joint name="r_finger_coupling" joint1="r_finger_left_joint" joint2="r_finger_right_joint"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <!-- Right arm: joint torque motors, N m. -->
    <motor name="r_s0_motor" joint="r_s0" ctrlrange="-50 50"/>
    <motor name="r_s1_motor" joint="r_s1" ctrlrange="-50 50"/>
    <motor name="r_e0_motor" joint="r_e0" ctrlrange="-50 50"/>
    <motor name="r_e1_motor" joint="r_e1" ctrlrange="-50 50"/>
    <motor name="r_w0_motor" joint="r_w0" ctrlrange="-15 15"/>
    <motor name="r_w1_motor" joint="r_w1" ctrlrange="-15 15"/>
    <motor name="r_w2_motor" joint="r_w2" ctrlrange="-15 15"/>
    <!-- Gripper: finger force along each finger's opening axis, N. -->
    <motor name="r_finger_left_motor" joint="r_finger_left_joint" ctrlrange="-40 40"/>
    <motor name="r_finger_right_motor" joint="r_finger_right_joint" ctrlrange="-40 40"/>
    <!-- Left arm: held still by the robot's own joint servos (it carries a camera). -->
    <position name="l_s0_servo" joint="l_s0" kp="600" ctrlrange="-1.7016 1.7016" forcerange="-50 50"/>
    <position name="l_s1_servo" joint="l_s1" kp="600" ctrlrange="-2.147 1.047" forcerange="-50 50"/>
    <position name="l_e0_servo" joint="l_e0" kp="600" ctrlrange="-3.0541 3.0541" forcerange="-50 50"/>
    <position name="l_e1_servo" joint="l_e1" kp="600" ctrlrange="-0.05 2.618" forcerange="-50 50"/>
    <position name="l_w0_servo" joint="l_w0" kp="200" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
    <position name="l_w1_servo" joint="l_w1" kp="200" ctrlrange="-1.5707 2.094" forcerange="-15 15"/>
    <position name="l_w2_servo" joint="l_w2" kp="200" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
  </actuator>
</mujoco>
