<!-- Test scene for the URDF robot package test_urdf_arm (sim_test.cc, "UrdfRobot"): the
     pick-place table and items of models/scenes/pick_place.xml, a plain calibration plate,
     one world camera, and the robot included by its URDF file. The sim serves that <include>
     with the MJCF MuJoCo compiles from the URDF, plus the URDF's transmission motors
     (docs/robot_packages.md, "URDF models"). The URDF's fixed world joint puts the robot's
     base at (0.25, -0.22, 0.72) in W, at the near edge of the table. -->
<mujoco model="urdf_arm_scene">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic"/>
  <statistic extent="2" center="0.5 0 0.8"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="10"/>
  </visual>

  <include file="../../../../../models/robots/test_urdf_arm/model.urdf"/>

  <worldbody>
    <light name="overhead" directional="true" pos="0.7 -0.2 3" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="0 0 0.05" rgba="0.35 0.35 0.37 1" contype="1" conaffinity="3"/>
    <camera name="overview" pos="1.8 -0.2 1.6" xyaxes="0 1 0 -0.6 0 0.8" fovy="50"/>
    <body name="table" pos="0.72 -0.2 0">
      <geom name="table_top" type="box" size="0.35 0.5 0.02" pos="0 0 0.70" rgba="0.58 0.55 0.50 1"
            contype="1" conaffinity="3"/>
    </body>
    <body name="object" pos="0.69 0 0.745">
      <freejoint name="object_free"/>
      <geom name="object_geom" type="box" size="0.05 0.0175 0.025" mass="0.15" rgba="1 0 0 1"
            contype="1" conaffinity="3" condim="4"/>
    </body>
    <body name="obstacle" pos="0.69 -0.215 0.79">
      <freejoint name="obstacle_free"/>
      <geom name="obstacle_geom" type="box" size="0.025 0.025 0.07" mass="2.0" rgba="0 0 1 1"
            contype="1" conaffinity="3"/>
    </body>
    <body name="pad" mocap="true" pos="0.69 -0.43 0.722">
      <geom name="pad_geom" type="box" size="0.06 0.06 0.002" rgba="0 1 0 1" contype="1" conaffinity="3"/>
    </body>
    <body name="chessboard" mocap="true" pos="0.55 -0.35 0.725" quat="0 1 0 0">
      <geom name="chessboard_plate" type="box" contype="0" conaffinity="0" rgba="1 1 1 1"
            size="0.24 0.18 0.002" pos="0.16 0.10 0.002"/>
    </body>
  </worldbody>

  <contact>
    <exclude body1="table" body2="pad"/>
  </contact>
</mujoco>
