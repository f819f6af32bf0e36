<?xml version="1.0"?>
<!-- cup.urdf -- a cup: 0.08 m across, 0.10 m high, its handle towards +x. Its frame is at the centre of its cylinder, x forward, z up. -->
<robot name="cup">
  <material name="cup_color"><color rgba="0.85 0.25 0.2 1"/></material>
  <link name="cup">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000273333" ixy="0" ixz="0" iyy="0.000350417" iyz="0" izz="0.000290417"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/cup.stl"/></geometry>
      <material name="cup_color"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
    <collision name="handle">
      <origin xyz="0.0525 0 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.012 0.06"/></geometry>
    </collision>
  </link>
</robot>
