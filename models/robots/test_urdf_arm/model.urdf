<?xml version="1.0"?>
<!-- test_urdf_arm: a small 6-DOF arm with a parallel-jaw hand, given only as URDF with
     primitive collision geometry (boxes, cylinders, spheres; no meshes). It exists to show and
     test that a URDF robot loads through the same package path as an MJCF one
     (docs/robot_packages.md, "URDF models").
     Kinematics: shoulder_pan about base z; shoulder_lift and elbow about horizontal axes
     (their frames turned by origin rpy); three wrist joints; a fixed flange -> hand joint with
     a general rpy; two prismatic fingers; a fixed tool centre point link "tcp" between the
     pads (frame G). The "world" link and the fixed joint world_to_base place the base at
     (0.25, -0.22, 0.72) m in the world, the near edge of the pick-place table.
     Actuators are the <transmission> elements (EffortJointInterface: a torque or force motor on
     the joint, gear = mechanicalReduction, limited by the joint's <limit effort>).
     Inertials are rough values for light aluminium links (masses 0.05-2 kg). Geometry leaves
     a gap between links that are not parent and child, since MuJoCo collides those. -->
<robot name="test_urdf_arm">
  <mujoco>
    <!-- MuJoCo's URDF import fuses links without a joint into their parent unless told not
         to; the stack needs base_link, hand and tcp as bodies of their own. -->
    <compiler fusestatic="false" discardvisual="true"/>
  </mujoco>

  <link name="world"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0.25 -0.22 0.72" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="2.0"/>
      <inertia ixx="0.0035" ixy="0" ixz="0" iyy="0.0035" iyz="0" izz="0.0036"/>
    </inertial>
    <collision name="base_geom">
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="2.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0019"/>
    </inertial>
    <collision name="link1_geom">
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="link2">
    <!-- The upper arm runs along +y of its frame. -->
    <inertial>
      <origin xyz="0.005 0.15 0" rpy="1.5707963267948966 0 0.1"/>
      <mass value="1.5"/>
      <inertia ixx="0.012" ixy="0.0002" ixz="0" iyy="0.012" iyz="0" izz="0.0012"/>
    </inertial>
    <collision name="link2_geom">
      <origin xyz="0 0.15 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
    <collision name="elbow_geom">
      <origin xyz="0 0.3 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.3 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="30" velocity="2.5"/>
    <dynamics damping="0.3"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0.125 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0055" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0055"/>
    </inertial>
    <collision name="link3_geom">
      <origin xyz="0 0.125 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0.25 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="3.0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.5"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="link4_geom">
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="3.0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.5"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
    <collision name="link5_geom">
      <origin xyz="0 0 0.04"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3" type="continuous">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="3.0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision name="link6_geom">
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="flange_to_hand" type="fixed">
    <parent link="link6"/>
    <child link="hand"/>
    <origin xyz="0.002 -0.001 0.04" rpy="0.02 -0.03 0.7853981633974483"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.01"/>
      <mass value="0.4"/>
      <inertia ixx="0.00035" ixy="0" ixz="0" iyy="0.00007" iyz="0" izz="0.0004"/>
    </inertial>
    <collision name="palm_geom">
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.04 0.1 0.02"/></geometry>
    </collision>
  </link>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <dynamics damping="2"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.005 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.000005"/>
    </inertial>
    <collision name="finger_left_pad">
      <origin xyz="0 0.005 0"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <dynamics damping="2"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.005 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.000005"/>
    </inertial>
    <collision name="finger_right_pad">
      <origin xyz="0 -0.005 0"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
  </link>

  <joint name="hand_to_tcp" type="fixed">
    <parent link="hand"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.05"/>
  </joint>
  <link name="tcp"/>

  <transmission name="shoulder_pan_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_pan"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_pan_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="shoulder_lift_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_lift"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_lift_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="elbow_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="elbow"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="elbow_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_1_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_2_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_2_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_3_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_3"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_3_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="finger_left_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="finger_left_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="finger_left_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="finger_right_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="finger_right_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="finger_right_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
