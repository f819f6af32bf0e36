<?xml version="1.0"?>
<!-- breakfast-cereal.urdf -- a cereal box: 0.19 m (x) by 0.07 m (y), 0.30 m high; its narrow faces look along x. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="breakfast-cereal">
  <material name="breakfast-cereal_color"><color rgba="0.9 0.75 0.2 1"/></material>
  <link name="breakfast-cereal">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00316333" ixy="0" ixz="0" iyy="0.00420333" iyz="0" izz="0.00136667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/breakfast-cereal.stl"/></geometry>
      <material name="breakfast-cereal_color"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.19 0.07 0.3"/></geometry>
    </collision>
  </link>
</robot>
