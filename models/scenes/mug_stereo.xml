<!-- A mug on a table seen by a parallel stereo pair like Nao's head (paper 000,
     Fig. 9 experiment). World W: table top at z = 0, z up. The mug (body "mug",
     free joint, frame O at its bottom centre, z up, as models/objects/mug.obj)
     is placed by the caller; mug.stl holds the same triangles as mug.obj
     (MuJoCo 2.2.2 reads only the first group of an OBJ). Cameras "left" and
     "right": 640x480, fovy 47.6 deg (Nao), 6 cm apart along the head's x axis,
     parallel optical axes, about 0.4 m from the mug, looking down 40 degrees. -->
<mujoco model="mug_stereo">
  <compiler angle="radian" meshdir="../objects"/>
  <option gravity="0 0 0"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
  </visual>
  <asset>
    <mesh name="mug" file="mug.stl"/>
    <material name="board_white" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="board_black" rgba="0 0 0 1" specular="0" shininess="0"/>
  </asset>
  <worldbody>
    <light pos="0.1 0.3 1.0" dir="-0.1 -0.3 -1" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
    <geom name="table" type="box" pos="0 0 -0.02" size="0.6 0.6 0.02" rgba="0.32 0.3 0.28 1"
          contype="0" conaffinity="0"/>
    <!-- Head: x axis to the camera's right (-y in W), looking along +x and down. -->
    <body name="head" pos="-0.31 0 0.30">
      <camera name="left" pos="0 0.03 0" xyaxes="0 -1 0 0.643 0 0.766" fovy="47.6"/>
      <camera name="right" pos="0 -0.03 0" xyaxes="0 -1 0 0.643 0 0.766" fovy="47.6"/>
    </body>
    <body name="mug" pos="0 0 0">
      <freejoint name="mug_free"/>
      <geom name="mug" type="mesh" mesh="mug" rgba="0.85 0.8 0.7 1" contype="0" conaffinity="0"
            mass="0.3"/>
    </body>
    <include file="chessboard_free_body.xml"/>
  </worldbody>
</mujoco>
