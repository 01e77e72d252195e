<!-- Test scene for the robot package test_sensor_rig (sim_devices_test.cc): a table whose
     top face is at z = 0.70 in W, a fixed sphere (the bump, radius 0.01 m) that the scene
     file places on it, a calibration plate (unused), and the rig above. With the bump at
     (x, y), the palm's bottom face touches the bump's top at lift = -0.2 m. -->
<mujoco model="sensor_rig_scene">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>

  <include file="../../../../../models/robots/test_sensor_rig/model.xml"/>

  <worldbody>
    <light name="overhead" directional="true" pos="0.5 0 3" dir="0 0 -1"/>
    <body name="table" pos="0.5 0 0">
      <geom name="table_top" type="box" size="0.3 0.3 0.02" pos="0 0 0.68" contype="1" conaffinity="1"/>
    </body>
    <body name="bump" mocap="true" pos="0.5 0 0.71">
      <geom name="bump_geom" type="sphere" size="0.01" contype="1" conaffinity="1" rgba="1 0 0 1"/>
    </body>
    <body name="chessboard" mocap="true" pos="0.5 0 0.5">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" size="0.1 0.1 0.002"/>
    </body>
  </worldbody>
</mujoco>
