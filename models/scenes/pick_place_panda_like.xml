<!-- Pick-and-place scene of paper 002 (section 3) with the panda_like robot: the same
     table, red object, blue obstacle, green target pad and calibration chessboard as
     pick_place.xml (same world coordinates), the Baxter-like robot replaced by a
     Panda-like arm standing on its stand at the near edge of the table (base at
     (0.25, -0.22, 0.72) in W, set by the package's model.xml), so W != B here.
     World frame W: z up, x forward (away from the robot), y to its left.
     Item poses written here are only initial values: the sim samples them per seed from the
     regions in pick_place_panda_like.json. Colours are pure and saturated (specular 0);
     the table and floor are neutral. Every world geom sets rgba explicitly.
     Collision classes: robot geoms contype=2 conaffinity=1; world geoms contype=1
     conaffinity=3 (they collide with the robot and with each other). -->
<mujoco model="pick_place_panda_like">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <!-- Fixed statistic so that the render near/far planes (znear*extent, zfar*extent)
       do not depend on where items or the hidden chessboard happen to be. -->
  <statistic extent="2" center="0.5 0 0.8"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="10"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <asset>
    <material name="floor_grey" rgba="0.35 0.35 0.37 1" specular="0" shininess="0"/>
    <material name="table_wood" rgba="0.58 0.55 0.50 1" specular="0" shininess="0"/>
    <material name="item_red" rgba="1 0 0 1" specular="0" shininess="0"/>
    <material name="item_blue" rgba="0 0 1 1" specular="0" shininess="0"/>
    <material name="item_green" rgba="0 1 0 1" specular="0" shininess="0"/>
    <material name="board_white" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="board_black" rgba="0 0 0 1" specular="0" shininess="0"/>
  </asset>

  <include file="../robots/panda_like/model.xml"/>

  <worldbody>
    <light name="overhead" directional="true" pos="0.7 -0.2 3" dir="0 0 -1"
           diffuse="0.55 0.55 0.55" specular="0 0 0" castshadow="false"/>
    <light name="fill" directional="false" pos="1.6 0.6 2.4" dir="-0.45 -0.35 -0.8"
           diffuse="0.25 0.25 0.25" specular="0 0 0" castshadow="false"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_grey" rgba="0.35 0.35 0.37 1" contype="1" conaffinity="3"/>

    <!-- Table: top surface at z = 0.72 m, centred at (0.72, -0.2), 0.7 m (x) by 1.0 m (y). -->
    <body name="table" pos="0.72 -0.2 0">
      <geom name="table_top" type="box" size="0.35 0.5 0.02" pos="0 0 0.70" material="table_wood" rgba="0.58 0.55 0.50 1"
            contype="1" conaffinity="3" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_1" type="box" size="0.025 0.025 0.34" pos="0.31 0.46 0.34" material="table_wood" rgba="0.58 0.55 0.50 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_2" type="box" size="0.025 0.025 0.34" pos="-0.31 0.46 0.34" material="table_wood" rgba="0.58 0.55 0.50 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_3" type="box" size="0.025 0.025 0.34" pos="0.31 -0.46 0.34" material="table_wood" rgba="0.58 0.55 0.50 1" contype="1" conaffinity="3"/>
      <geom name="table_leg_4" type="box" size="0.025 0.025 0.34" pos="-0.31 -0.46 0.34" material="table_wood" rgba="0.58 0.55 0.50 1" contype="1" conaffinity="3"/>
    </body>

    <!-- Red object to pick: 0.10 x 0.035 x 0.05 m box, 0.15 kg; its major axis is body x.
         Contact softness matches the finger pads' (solref/solimp of the robot's "finger"
         class): with MuJoCo's default solref 0.02 mixed in, the light fingers sink into the
         box under large grip forces and at 40 N pass through it. -->
    <body name="object" pos="0.69 0 0.745">
      <freejoint name="object_free"/>
      <geom name="object_geom" type="box" size="0.05 0.0175 0.025" mass="0.15" material="item_red" rgba="1 0 0 1"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001"
            solref="0.004 1" solimp="0.95 0.99 0.001"/>
    </body>

    <!-- Blue obstacle: 0.05 x 0.05 x 0.14 m, heavy (2 kg) and free, so a hard knock moves it. -->
    <body name="obstacle" pos="0.69 -0.215 0.79">
      <freejoint name="obstacle_free"/>
      <geom name="obstacle_geom" type="box" size="0.025 0.025 0.07" mass="2.0" material="item_blue" rgba="0 0 1 1"
            contype="1" conaffinity="3" condim="3" friction="0.8 0.005 0.0001"/>
    </body>

    <!-- Green target pad: 0.12 x 0.12 x 0.004 m, fixed to the table (a mocap body, so the
         sim can place it per seed); its top surface (z = 0.724) is where the object lands. -->
    <body name="pad" mocap="true" pos="0.69 -0.43 0.722">
      <geom name="pad_geom" type="box" size="0.06 0.06 0.002" material="item_green" rgba="0 1 0 1"
            contype="1" conaffinity="3" condim="4" friction="1.0 0.005 0.0001"/>
    </body>

    <!-- Chessboard for calibration: 10 x 7 squares of 0.04 m (9 x 6 inner corners) on a
         white plate with a 0.04 m white border. Board frame = this body's frame: origin at
         an inner corner, x along the columns, y along the rows, z = x cross y; inner corner
         (i, j) is at (0.04 i, 0.04 j, 0). The pattern face is the plane z = 0 and looks along
         -z: a camera that sees the pattern sees board z pointing away from it, as in OpenCV.
         The white face is 0.2 mm and the black squares 0.4 mm proud of that plane (toward -z)
         so that the board can lie exactly on the table without z-fighting; the plate lies
         behind, z in [-0.0002, 0.004].
         Visual only (contype=conaffinity=0); the sim teleports it (mocap) and hides it far
         away. Square (a, b), a = 0..9 along x, b = 0..6 along y, centred at
         (0.04 (a - 0.5), 0.04 (b - 0.5)), is black when a + b is even.
         (Square geoms generated by a small script from those numbers.) -->
    <body name="chessboard" mocap="true" pos="0.55 -0.35 0.725" quat="0 1 0 0">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" material="board_white" rgba="1 1 1 1" size="0.2400 0.1800 0.0021" pos="0.1600 0.1000 0.0019"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="-0.0200 -0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0600 -0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1400 -0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2200 -0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3000 -0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0200 0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1000 0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1800 0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2600 0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3400 0.0200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="-0.0200 0.0600 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0600 0.0600 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1400 0.0600 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2200 0.0600 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3000 0.0600 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0200 0.1000 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1000 0.1000 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1800 0.1000 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2600 0.1000 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3400 0.1000 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="-0.0200 0.1400 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0600 0.1400 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1400 0.1400 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2200 0.1400 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3000 0.1400 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0200 0.1800 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1000 0.1800 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1800 0.1800 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2600 0.1800 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3400 0.1800 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="-0.0200 0.2200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.0600 0.2200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.1400 0.2200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.2200 0.2200 -0.0003"/>
      <geom type="box" material="board_black" rgba="0 0 0 1" contype="0" conaffinity="0" size="0.0200 0.0200 0.0001" pos="0.3000 0.2200 -0.0003"/>
    </body>
  </worldbody>

  <contact>
    <exclude body1="table" body2="pad"/>
  </contact>
</mujoco>
