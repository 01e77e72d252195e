<!-- Orientation data set scene (paper 002, Sec. 3.3): the right hand camera's view of the
     red object on the table, for `autograsp dataset orientation` and
     `autograsp eval orientation` (src/autograsp/eval/orientation_dataset.h).
     The camera "right_hand_camera" has the robot's hand camera's intrinsics (fovy 60 deg,
     rendered 640x480, models/robots/baxter_like/model.xml) and sits at the world origin looking
     down (-z); the table and the object are free bodies the generator places below it
     (distance, offset, tilt), and it sets the object's box size per sample.
     Lights and materials as models/scenes/pick_place.xml (the generator scales the lights). -->
<mujoco model="orientation_dataset">
  <compiler angle="radian" autolimits="true"/>
  <statistic extent="2" center="0 0 -0.5"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="4"/>
    <map znear="0.01" zfar="10"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <asset>
    <material name="table_wood" rgba="0.58 0.55 0.50 1" specular="0" shininess="0"/>
    <material name="item_red" rgba="1 0 0 1" specular="0" shininess="0"/>
  </asset>

  <worldbody>
    <light name="overhead" directional="true" pos="0 0 2" dir="0 0 -1"
           diffuse="0.55 0.55 0.55" specular="0 0 0" castshadow="false"/>
    <light name="fill" directional="false" pos="0.9 0.6 1.0" dir="-0.45 -0.35 -0.8"
           diffuse="0.25 0.25 0.25" specular="0 0 0" castshadow="false"/>
    <camera name="right_hand_camera" pos="0 0 0" fovy="60"/>

    <!-- Table top: its body frame's origin is the centre of the top surface (z up). -->
    <body name="table" pos="0 0 -0.35">
      <freejoint name="table_free"/>
      <geom name="table_top" type="box" size="0.8 0.8 0.02" pos="0 0 -0.02" material="table_wood"
            rgba="0.58 0.55 0.50 1" contype="0" conaffinity="0"/>
    </body>

    <!-- The red object: box centred on its body frame, x along its major axis. -->
    <body name="object" pos="0 0 -0.325">
      <freejoint name="object_free"/>
      <geom name="object_geom" type="box" size="0.05 0.0175 0.025" material="item_red"
            rgba="1 0 0 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
