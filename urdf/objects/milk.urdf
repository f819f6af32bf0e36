<?xml version="1.0"?>
<!-- milk.urdf -- a milk carton: 0.095 m (x) by 0.06 m (y), 0.20 m high. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="milk">
  <material name="milk_color"><color rgba="0.95 0.95 0.92 1"/></material>
  <link name="milk">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00290667" ixy="0" ixz="0" iyy="0.00326833" iyz="0" izz="0.000841667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/milk.stl"/></geometry>
      <material name="milk_color"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.095 0.06 0.2"/></geometry>
    </collision>
  </link>
</robot>
