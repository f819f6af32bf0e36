<?xml version="1.0"?>
<!-- spoon.urdf -- a spoon: 0.15 m long (x), 0.03 m wide, 0.01 m high. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="spoon">
  <material name="spoon_color"><color rgba="0.75 0.75 0.78 1"/></material>
  <link name="spoon">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.5e-06" ixy="0" ixz="0" iyy="5.65e-05" iyz="0" izz="5.85e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/spoon.stl"/></geometry>
      <material name="spoon_color"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.03 0.01"/></geometry>
    </collision>
  </link>
</robot>
