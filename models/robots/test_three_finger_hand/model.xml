<!-- test_three_finger_hand: a three-finger hand on a one-joint wrist, each finger a
     proximal and a distal link coupled 1:1 (a joint equality constraint, distal = proximal)
     and driven by one motor on a fixed tendon over both joints (torque on each joint = the
     motor's, N m): the Barrett BH8's transmission in miniature, for testing the sim's
     multi-finger hand (coupling, breakaway, strain gauges, finger contacts) in
     src/autograsp/sim/test/sim_devices_test.cc. Units: metres, kilograms, radians.
     The base hangs fixed at (0.5, 0, 1.0) in W; the palm's bottom face is its frame's x-y
     plane. Fingers: hinges 0.04 m from the palm's axis at 0, 120 and 240 deg, links hanging
     down (proximal 0.05 m, capsule radius 0.006; distal 0.03 m, radius 0.005), closing
     (positive) toward the axis. Finger geoms collide with the world but not with each other
     (contype 2, conaffinity 1). -->
<mujoco model="test_three_finger_hand">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="hand_base" pos="0.5 0 1.0">
      <body name="palm" pos="0 0 0">
        <joint name="wrist" type="hinge" axis="0 0 1" range="-3.14159 3.14159" damping="1"/>
        <geom name="palm_geom" type="cylinder" size="0.05 0.005" pos="0 0 0.005" mass="0.3" contype="0"
              conaffinity="0" rgba="0.3 0.3 0.35 1"/>
        <site name="tcp" pos="0 0 -0.06" size="0.005"/>
        <body name="f1_proximal" pos="0.040000 0.000000 0" axisangle="0 0 1 3.141592654">
          <joint name="f1_proximal_joint" type="hinge" axis="0 -1 0" range="0 1.2" damping="0.02" armature="0.0005"/>
          <geom name="f1_proximal_link" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.006" contype="2" conaffinity="1"
                rgba="0.7 0.7 0.75 1"/>
          <body name="f1_distal" pos="0 0 -0.05">
            <joint name="f1_distal_joint" type="hinge" axis="0 -1 0" range="0 1.0" damping="0.02" armature="0.0005"/>
            <geom name="f1_distal_link" type="capsule" fromto="0 0 0 0 0 -0.03" size="0.005" contype="2" conaffinity="1"
                  rgba="0.8 0.8 0.85 1"/>
          </body>
        </body>
        <body name="f2_proximal" pos="-0.020000 0.034641 0" axisangle="0 0 1 5.235987756">
          <joint name="f2_proximal_joint" type="hinge" axis="0 -1 0" range="0 1.2" damping="0.02" armature="0.0005"/>
          <geom name="f2_proximal_link" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.006" contype="2" conaffinity="1"
                rgba="0.7 0.7 0.75 1"/>
          <body name="f2_distal" pos="0 0 -0.05">
            <joint name="f2_distal_joint" type="hinge" axis="0 -1 0" range="0 1.0" damping="0.02" armature="0.0005"/>
            <geom name="f2_distal_link" type="capsule" fromto="0 0 0 0 0 -0.03" size="0.005" contype="2" conaffinity="1"
                  rgba="0.8 0.8 0.85 1"/>
          </body>
        </body>
        <body name="f3_proximal" pos="-0.020000 -0.034641 0" axisangle="0 0 1 7.330382858">
          <joint name="f3_proximal_joint" type="hinge" axis="0 -1 0" range="0 1.2" damping="0.02" armature="0.0005"/>
          <geom name="f3_proximal_link" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.006" contype="2" conaffinity="1"
                rgba="0.7 0.7 0.75 1"/>
          <body name="f3_distal" pos="0 0 -0.05">
            <joint name="f3_distal_joint" type="hinge" axis="0 -1 0" range="0 1.0" damping="0.02" armature="0.0005"/>
            <geom name="f3_distal_link" type="capsule" fromto="0 0 0 0 0 -0.03" size="0.005" contype="2" conaffinity="1"
                  rgba="0.8 0.8 0.85 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="f1_coupling" joint1="f1_distal_joint" joint2="f1_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="f2_coupling" joint1="f2_distal_joint" joint2="f2_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="f3_coupling" joint1="f3_distal_joint" joint2="f3_proximal_joint" polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>
  <tendon>
    <fixed name="f1_tendon">
      <joint joint="f1_proximal_joint" coef="1"/>
      <joint joint="f1_distal_joint" coef="1"/>
    </fixed>
    <fixed name="f2_tendon">
      <joint joint="f2_proximal_joint" coef="1"/>
      <joint joint="f2_distal_joint" coef="1"/>
    </fixed>
    <fixed name="f3_tendon">
      <joint joint="f3_proximal_joint" coef="1"/>
      <joint joint="f3_distal_joint" coef="1"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="wrist_motor" joint="wrist" ctrlrange="-5 5"/>
    <motor name="f1_motor" tendon="f1_tendon" ctrlrange="-0.5 0.5"/>
    <motor name="f2_motor" tendon="f2_tendon" ctrlrange="-0.5 0.5"/>
    <motor name="f3_motor" tendon="f3_tendon" ctrlrange="-0.5 0.5"/>
  </actuator>
</mujoco>
