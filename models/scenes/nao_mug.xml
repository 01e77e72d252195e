<!-- The paper-000 set-up (section IV, "Grab a Mug"): the nao_like robot standing at a small
     table with a mug in front of it, within the right arm's reach. World frame W: the floor at
     z = 0, x forward (away from the robot), y to its left, z up; the robot's base (pelvis) at
     (0, 0, 0.24809), its torso frame at (0, 0, 0.33309) standing, the right shoulder at
     (0, -0.098, 0.43309) (models/robots/nao_like/model.xml).
     Table: top at z = 0.28 m (about half Nao's 0.57 m height), front edge at x = 0.12 m,
     0.26 m deep, 0.40 m wide. The mug: models/objects/mug.stl (the mesh the mug detector
     uses: outer radius 0.040 m, height 0.095 m, handle out to 0.072 m along its x), on a
     free body whose frame is the centre of a collision cylinder of the mug's body (radius
     0.040, height 0.095; geom group 3, not rendered); the mesh is visual only, its frame O
     (bottom centre) at z = -0.0475 in the body; the handle collides as three capsules.
     Item poses here are initial values: the sim places the mug per seed from nao_mug.json.
     Collision classes: robot geoms contype=2 conaffinity=1; world geoms contype=1
     conaffinity=3. Colours: neutral table and floor, the mug's as in the detector's scenes. -->
<mujoco model="nao_mug">
  <compiler angle="radian" autolimits="true" meshdir="../objects"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <!-- Fixed statistic: render near/far planes (znear*extent, zfar*extent) independent of
       where the hidden chessboard is. -->
  <statistic extent="1" center="0.15 0 0.3"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="10"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
  </visual>

  <asset>
    <mesh name="mug" file="mug.stl"/>
    <material name="floor_grey" rgba="0.35 0.35 0.37 1" specular="0" shininess="0"/>
    <material name="table_wood" rgba="0.32 0.3 0.28 1" specular="0" shininess="0"/>
    <material name="board_white" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="board_black" rgba="0 0 0 1" specular="0" shininess="0"/>
  </asset>

  <include file="../robots/nao_like/model.xml"/>

  <worldbody>
    <light name="key" pos="0.3 0.3 1.2" dir="-0.1 -0.3 -1" diffuse="0.5 0.5 0.5" specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_grey" rgba="0.35 0.35 0.37 1" contype="1" conaffinity="3"/>

    <!-- Table: top surface at z = 0.28 m, x from 0.12 to 0.38 m, y from -0.20 to 0.20 m. -->
    <body name="table" pos="0.25 0 0">
      <geom name="table_top" type="box" size="0.13 0.2 0.01" pos="0 0 0.27" material="table_wood" rgba="0.32 0.3 0.28 1"
            contype="1" conaffinity="3" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_1" type="box" size="0.012 0.012 0.13" pos="0.11 0.18 0.13" material="table_wood" rgba="0.32 0.3 0.28 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_2" type="box" size="0.012 0.012 0.13" pos="-0.11 0.18 0.13" material="table_wood" rgba="0.32 0.3 0.28 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_3" type="box" size="0.012 0.012 0.13" pos="0.11 -0.18 0.13" material="table_wood" rgba="0.32 0.3 0.28 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_4" type="box" size="0.012 0.012 0.13" pos="-0.11 -0.18 0.13" material="table_wood" rgba="0.32 0.3 0.28 1" contype="1" conaffinity="3"/>
    </body>

    <!-- The mug, 0.3 kg (as in the detector's scenes), inertia of a thin-walled cylinder. -->
    <body name="mug" pos="0.19 -0.03 0.3280">
      <freejoint name="mug_free"/>
      <inertial pos="0 0 0" mass="0.3" diaginertia="4.7e-4 4.7e-4 4.8e-4"/>
      <geom name="mug_geom" type="cylinder" size="0.04 0.0475" group="3" rgba="0.85 0.8 0.7 1"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001"
            solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <!-- The handle's collision: its arc (radius 0.030 about (0.038, 0, 0) in the x-z plane,
           8 x 12 mm section) as three capsules, group 3 like the body's. -->
      <geom name="mug_handle_outer" type="capsule" fromto="0.068 0 -0.015 0.068 0 0.015" size="0.004" group="3"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <geom name="mug_handle_upper" type="capsule" fromto="0.040 0 0.030 0.068 0 0.015" size="0.004" group="3"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <geom name="mug_handle_lower" type="capsule" fromto="0.040 0 -0.030 0.068 0 -0.015" size="0.004" group="3"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <geom name="mug_visual" type="mesh" mesh="mug" pos="0 0 -0.0475" rgba="0.85 0.8 0.7 1" contype="0" conaffinity="0"/>
    </body>

    <!-- Chessboard for calibration at Nao's scale: 10 x 7 squares of 0.015 m (9 x 6 inner
         corners) on a white plate with a 0.015 m border. Board frame = this body's frame:
         origin at an inner corner, x along the columns, y along the rows; inner corner
         (i, j) at (0.015 i, 0.015 j, 0); the pattern face looks along -z (as OpenCV sees a
         board). Square (a, b), a = 0..9, b = 0..6, centred at (0.015 (a - 0.5), 0.015 (b - 0.5)),
         is black when a + b is even. Visual only; a mocap body the sim places and hides.
         (Square geoms generated by a small script from those numbers.) -->
    <body name="chessboard" mocap="true" pos="0.25 0.1 0.281" quat="0 1 0 0">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" material="board_white" rgba="1 1 1 1" size="0.0900 0.0675 0.0021" pos="0.0600 0.0375 0.0019"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="-0.0075 -0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="-0.0075 0.0225 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="-0.0075 0.0525 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="-0.0075 0.0825 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0075 0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0075 0.0375 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0075 0.0675 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0225 -0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0225 0.0225 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0225 0.0525 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0225 0.0825 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0375 0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0375 0.0375 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0375 0.0675 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0525 -0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0525 0.0225 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0525 0.0525 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0525 0.0825 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0675 0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0675 0.0375 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0675 0.0675 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0825 -0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0825 0.0225 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0825 0.0525 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0825 0.0825 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0975 0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0975 0.0375 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.0975 0.0675 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1125 -0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1125 0.0225 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1125 0.0525 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1125 0.0825 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1275 0.0075 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1275 0.0375 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0075 0.0075 0.0001" pos="0.1275 0.0675 -0.0003"/>
    </body>
  </worldbody>
</mujoco>
