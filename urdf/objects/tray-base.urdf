<?xml version="1.0"?>
<!-- tray-base.urdf -- the block a tray rests on: 0.33 m by 0.22 m, 0.05 m high, shorter than the tray so that its rims overhang for the fingers. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="tray-base">
  <material name="tray-base_color"><color rgba="0.4 0.4 0.42 1"/></material>
  <link name="tray-base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00848333" ixy="0" ixz="0" iyy="0.0185667" iyz="0" izz="0.0262167"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/tray-base.stl"/></geometry>
      <material name="tray-base_color"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.33 0.22 0.05"/></geometry>
    </collision>
  </link>
</robot>
