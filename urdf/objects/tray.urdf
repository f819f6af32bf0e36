<?xml version="1.0"?>
<!-- tray.urdf -- a tray: 0.45 m (x) by 0.30 m (y), a 0.01 m plate whose top is at z -0.005, inside a rim 0.03 m high and 0.01 m thick; up to three upright objects stand on it with room left at its -x rim for a gripper. Its frame is at the centre of its bounding box, x forward, z up. -->
<robot name="tray">
  <material name="tray_color"><color rgba="0.55 0.35 0.2 1"/></material>
  <link name="tray">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00606" ixy="0" ixz="0" iyy="0.01356" iyz="0" izz="0.0195"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/tray.stl"/></geometry>
      <material name="tray_color"/>
    </visual>
    <collision name="plate">
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.45 0.3 0.01"/></geometry>
    </collision>
    <collision name="left_rim">
      <origin xyz="0 0.145 0" rpy="0 0 0"/>
      <geometry><box size="0.45 0.01 0.03"/></geometry>
    </collision>
    <collision name="right_rim">
      <origin xyz="0 -0.145 0" rpy="0 0 0"/>
      <geometry><box size="0.45 0.01 0.03"/></geometry>
    </collision>
    <collision name="back_rim">
      <origin xyz="0.22 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.03"/></geometry>
    </collision>
    <collision name="front_rim">
      <origin xyz="-0.22 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.03"/></geometry>
    </collision>
  </link>
</robot>
