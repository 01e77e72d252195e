<!-- Test scene for the robot package test_three_finger_hand (sim_devices_test.cc): the hand
     over a fixed stop disk (radius 0.02 m, from 0.02 to 0.04 m below the palm, on the palm's
     axis) that only the proximal links can reach: each stops when its capsule touches the
     disk's lower edge, at 0.02 cos(t) - 0.04 sin(t) = 0.006, t = 0.329 rad. A table far below
     carries one block (the scene needs an object). -->
<mujoco model="three_finger_scene">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>

  <include file="../../../../../models/robots/test_three_finger_hand/model.xml"/>

  <worldbody>
    <light name="overhead" directional="true" pos="0.5 0 3" dir="0 0 -1"/>
    <geom name="stop_disk" type="cylinder" size="0.02 0.01" pos="0.5 0 0.97" contype="1" conaffinity="2"
          rgba="1 0 0 1"/>
    <body name="table" pos="0.5 0 0">
      <geom name="table_top" type="box" size="0.3 0.3 0.02" pos="0 0 0.48" contype="1" conaffinity="1"/>
    </body>
    <body name="block" pos="0.3 0.2 0.52">
      <freejoint name="block_free"/>
      <geom name="block_geom" type="box" size="0.02 0.02 0.02" mass="0.1" contype="1" conaffinity="1"/>
    </body>
    <body name="chessboard" mocap="true" pos="0.5 0 0.3">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" size="0.1 0.1 0.002"/>
    </body>
  </worldbody>
</mujoco>
