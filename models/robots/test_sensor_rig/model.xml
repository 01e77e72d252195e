<!-- test_sensor_rig: a one-axis press with a wrist force/torque sensor, a tactile palm and a
     small parallel jaw, for testing the sim's F/T and tactile drivers against known loads
     (src/autograsp/sim/test/sim_devices_test.cc). Units: metres, kilograms, radians.
     The base hangs fixed at (0.5, 0, 1.0) in W. The lift slides along W z (positive up) and
     carries the tool through the wrist sensor: the sensor frame wrist_ft is the tool body's
     frame, axes along W. Below it, the palm (0.1 x 0.1 m, bottom face 0.08 m below the base at
     lift = 0) carries the tactile pad frame palm_tactile on its bottom face, facing down
     (its z = -W z, x = W x, y = -W y). Masses: carriage 1.0 kg; tool 0.5 kg palm + 2 x 0.05 kg
     fingers, so the sensor carries 0.6 kg. -->
<mujoco model="test_sensor_rig">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="rig_base" pos="0.5 0 1.0">
      <body name="carriage" pos="0 0 0">
        <joint name="lift" type="slide" axis="0 0 1" range="-0.3 0.1" damping="20"/>
        <geom name="carriage_geom" type="box" size="0.03 0.03 0.02" mass="1.0" contype="0" conaffinity="0"
              rgba="0.5 0.5 0.5 1"/>
        <body name="tool" pos="0 0 -0.04">
          <site name="wrist_ft" pos="0 0 0" size="0.005"/>
          <geom name="palm" type="box" size="0.05 0.05 0.01" pos="0 0 -0.03" mass="0.5" rgba="0.3 0.3 0.8 1"
                contype="1" conaffinity="1"/>
          <site name="palm_tactile" pos="0 0 -0.04" quat="0 1 0 0" size="0.005"/>
          <site name="tcp" pos="0 0 -0.04" size="0.005"/>
          <body name="finger_left" pos="0 0.03 -0.01">
            <joint name="finger_left_joint" type="slide" axis="0 1 0" range="0 0.015" damping="2"/>
            <geom name="finger_left_pad" type="box" size="0.01 0.003 0.008" mass="0.05" contype="0"
                  conaffinity="0" rgba="0.8 0.8 0.8 1"/>
          </body>
          <body name="finger_right" pos="0 -0.03 -0.01">
            <joint name="finger_right_joint" type="slide" axis="0 -1 0" range="0 0.015" damping="2"/>
            <geom name="finger_right_pad" type="box" size="0.01 0.003 0.008" mass="0.05" contype="0"
                  conaffinity="0" rgba="0.8 0.8 0.8 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="lift_motor" joint="lift" ctrlrange="-100 100"/>
    <motor name="finger_left_motor" joint="finger_left_joint" ctrlrange="-10 10"/>
    <motor name="finger_right_motor" joint="finger_right_joint" ctrlrange="-10 10"/>
  </actuator>
</mujoco>
