<?xml version="1.0"?>
<!-- bowl.urdf -- a bowl: 0.16 m across its rim, 0.06 m high, open at the top; its collision is a base disc and a ring of wall plates. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="bowl">
  <material name="bowl_color"><color rgba="0.3 0.5 0.8 1"/></material>
  <link name="bowl">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00073" ixy="0" ixz="0" iyy="0.00073" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/bowl.stl"/></geometry>
      <material name="bowl_color"/>
    </visual>
    <collision name="base">
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.01"/></geometry>
    </collision>
    <collision name="wall_0">
      <origin xyz="0.072 0 0.005" rpy="0 0 1.5708"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_1">
      <origin xyz="0.0623538 0.036 0.005" rpy="0 0 2.0944"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_2">
      <origin xyz="0.036 0.0623538 0.005" rpy="0 0 2.61799"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_3">
      <origin xyz="4.40873e-18 0.072 0.005" rpy="0 0 3.14159"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_4">
      <origin xyz="-0.036 0.0623538 0.005" rpy="0 0 3.66519"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_5">
      <origin xyz="-0.0623538 0.036 0.005" rpy="0 0 4.18879"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_6">
      <origin xyz="-0.072 8.81746e-18 0.005" rpy="0 0 4.71239"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_7">
      <origin xyz="-0.0623538 -0.036 0.005" rpy="0 0 5.23599"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_8">
      <origin xyz="-0.036 -0.0623538 0.005" rpy="0 0 5.75959"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_9">
      <origin xyz="-1.32262e-17 -0.072 0.005" rpy="0 0 6.28319"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_10">
      <origin xyz="0.036 -0.0623538 0.005" rpy="0 0 6.80678"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
    <collision name="wall_11">
      <origin xyz="0.0623538 -0.036 0.005" rpy="0 0 7.33038"/>
      <geometry><box size="0.04 0.006 0.05"/></geometry>
    </collision>
  </link>
</robot>
