<!-- Test scene for the nao_like package's one-motor hand (nao_like_sim_test.cc): the robot
     standing (models/robots/nao_like/model.xml), its right arm at home_q, and a fixed stop
     (a sphere of radius 3 mm) on the path of finger f1's distal link only: at the centre of
     that link where it passes with the finger's joints at 0.4 rad, (0.142588, -0.1107958,
     0.339353) in W. Closed form: at home_q the wrist is at (0.063377, -0.113, 0.328353) in W
     with axes x = (1, 0, 0), y = (0, 0, 1), z = (0, -1, 0); f1's proximal joint is at
     (0.045, 0.011, 0.00169) in the wrist frame, splayed 0.4 rad open, links 0.025 and
     0.020 m. Finger f2 passes 22 mm and the thumb 11 mm below the stop, clear of it. A small
     table far from the hand carries one block (the scene needs an object). -->
<mujoco model="nao_hand_block_scene">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <statistic extent="1" center="0.15 0 0.3"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>

  <include file="../../../../../models/robots/nao_like/model.xml"/>

  <worldbody>
    <light name="overhead" directional="true" pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="3"/>
    <geom name="finger_stop" type="sphere" size="0.003" pos="0.142588 -0.1107958 0.339353" contype="1" conaffinity="2"
          solref="0.004 1" solimp="0.95 0.99 0.001"
          rgba="1 0 0 1"/>
    <body name="table" pos="0.5 0.4 0">
      <geom name="table_top" type="box" size="0.1 0.1 0.01" pos="0 0 0.2" contype="1" conaffinity="3"/>
    </body>
    <body name="block" pos="0.5 0.4 0.23">
      <freejoint name="block_free"/>
      <geom name="block_geom" type="box" size="0.02 0.02 0.02" mass="0.1" contype="1" conaffinity="3"/>
    </body>
    <body name="chessboard" mocap="true" pos="0.5 0 -1">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" size="0.1 0.1 0.002"/>
    </body>
  </worldbody>
</mujoco>
