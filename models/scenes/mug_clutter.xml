<!-- A cluttered table seen by a parallel stereo pair like Nao's head, for the
     mug detector (paper 000, Sec. V-A; `autograsp eval mug-detect`). World W:
     table top at z = 0, z up. The head and cameras are those of
     mug_stereo.xml (640x480, fovy 47.6 deg, 6 cm baseline, parallel axes,
     40 degrees down). Every body has a free joint and is placed by the caller
     (bodies at z = -5 are out of view): the mug (frame O at its bottom
     centre, z up), and distractors whose geoms' sizes and colours the caller
     sets per image: boxes, cylinders (cans, bottles), spheres, flat sheets
     (paper, mats) and pencils (pencil.stl, size fixed). Each geom is named as its
     body. Light 0 and the headlight are varied by the caller. -->
<mujoco model="mug_clutter">
  <compiler angle="radian" meshdir="../objects"/>
  <option gravity="0 0 0"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
  </visual>
  <asset>
    <mesh name="mug" file="mug.stl"/>
    <mesh name="pencil" file="pencil.stl"/>
    <material name="board_white" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="board_black" rgba="0 0 0 1" specular="0" shininess="0"/>
  </asset>
  <worldbody>
    <light name="key" pos="0.1 0.3 1.0" dir="-0.1 -0.3 -1" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
    <geom name="table" type="box" pos="0.2 0 -0.02" size="0.8 0.8 0.02" rgba="0.32 0.3 0.28 1"
          contype="0" conaffinity="0"/>
    <!-- Head: x axis to the camera's right (-y in W), looking along +x and down. -->
    <body name="head" pos="-0.31 0 0.30">
      <camera name="left" pos="0 0.03 0" xyaxes="0 -1 0 0.643 0 0.766" fovy="47.6"/>
      <camera name="right" pos="0 -0.03 0" xyaxes="0 -1 0 0.643 0 0.766" fovy="47.6"/>
    </body>
    <body name="mug" pos="0 0 -5">
      <freejoint/>
      <geom name="mug" type="mesh" mesh="mug" rgba="0.85 0.8 0.7 1" contype="0" conaffinity="0"
            mass="0.3"/>
    </body>
    <body name="box0" pos="0 0 -5">
      <freejoint/>
      <geom name="box0" type="box" size="0.03 0.02 0.04" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="box1" pos="0 0 -5">
      <freejoint/>
      <geom name="box1" type="box" size="0.03 0.02 0.04" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="box2" pos="0 0 -5">
      <freejoint/>
      <geom name="box2" type="box" size="0.03 0.02 0.04" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="box3" pos="0 0 -5">
      <freejoint/>
      <geom name="box3" type="box" size="0.03 0.02 0.04" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="cylinder0" pos="0 0 -5">
      <freejoint/>
      <geom name="cylinder0" type="cylinder" size="0.03 0.05" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="cylinder1" pos="0 0 -5">
      <freejoint/>
      <geom name="cylinder1" type="cylinder" size="0.03 0.05" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="cylinder2" pos="0 0 -5">
      <freejoint/>
      <geom name="cylinder2" type="cylinder" size="0.03 0.05" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="cylinder3" pos="0 0 -5">
      <freejoint/>
      <geom name="cylinder3" type="cylinder" size="0.03 0.05" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="sphere0" pos="0 0 -5">
      <freejoint/>
      <geom name="sphere0" type="sphere" size="0.03" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="sphere1" pos="0 0 -5">
      <freejoint/>
      <geom name="sphere1" type="sphere" size="0.03" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="sheet0" pos="0 0 -5">
      <freejoint/>
      <geom name="sheet0" type="box" size="0.10 0.07 0.0005" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="sheet1" pos="0 0 -5">
      <freejoint/>
      <geom name="sheet1" type="box" size="0.10 0.07 0.0005" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="pencil0" pos="0 0 -5">
      <freejoint/>
      <geom name="pencil0" type="mesh" mesh="pencil" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <body name="pencil1" pos="0 0 -5">
      <freejoint/>
      <geom name="pencil1" type="mesh" mesh="pencil" rgba="0.5 0.5 0.5 1" contype="0" conaffinity="0" mass="0.1"/>
    </body>
    <include file="chessboard_free_body.xml"/>
  </worldbody>
</mujoco>
