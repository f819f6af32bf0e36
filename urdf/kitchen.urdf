<?xml version="1.0"?>
<!-- kitchen.urdf -- the IAI Bremen kitchen of cram-xform: the layout of the
     public iai_maps description (positions in the facts file), built from
     boxes so that containers are hollow and drawers and the fridge door move.

     World frame: x towards the sink counter, z up.  The sink counter (x 1.25 to
     1.82, top at 0.85 m, its top link iai_kitchen_sink_area_counter_top) and the
     kitchen island (x -1.47 to -0.67, surface kitchen_island_surface at 0.861 m)
     face each other across a free corridor from x -0.67 to 1.25.  The oven area
     continues the sink counter towards +y, the fridge (hollow, three shelves,
     its door on iai_fridge_door_joint opening into the corridor) towards -y.
     Walls close the room; cabinet bodies reach the floor, so the base cannot
     cross them.  Drawers are prismatic, 0 (closed) to 0.48 m. -->
<robot name="iai_kitchen">
  <material name="wood"><color rgba="0.85 0.8 0.7 1"/></material>
  <material name="counter_top"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="white"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="steel"><color rgba="0.7 0.72 0.75 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="wall"><color rgba="0.92 0.9 0.85 1"/></material>
  <material name="floor"><color rgba="0.6 0.55 0.5 1"/></material>

  <link name="iai_kitchen_root">
  </link>

  <joint name="floor_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="floor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- The floor, its top at z 0. -->
  <link name="floor">
    <visual><origin xyz="-0.0637 0.5 -0.01"/><geometry><box size="3.8725 5 0.02"/></geometry><material name="floor"/></visual>
    <collision><origin xyz="-0.0637 0.5 -0.01"/><geometry><box size="3.8725 5 0.02"/></geometry></collision>
  </link>

  <joint name="walls_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="walls"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- The walls: behind the counters (x 1.82), at y -2.0 and y 3.0, and behind the island (x -2.0). -->
  <link name="walls">
    <visual name="back_wall"><origin xyz="1.8475 0.5 1"/><geometry><box size="0.05 5 2"/></geometry><material name="wall"/></visual>
    <visual name="right_wall"><origin xyz="-0.0887 -2.025 1"/><geometry><box size="3.9225 0.05 2"/></geometry><material name="wall"/></visual>
    <visual name="left_wall"><origin xyz="-0.0887 3.025 1"/><geometry><box size="3.9225 0.05 2"/></geometry><material name="wall"/></visual>
    <visual name="front_wall"><origin xyz="-2.025 0.5 1"/><geometry><box size="0.05 5 2"/></geometry><material name="wall"/></visual>
    <collision name="back_wall"><origin xyz="1.8475 0.5 1"/><geometry><box size="0.05 5 2"/></geometry></collision>
    <collision name="right_wall"><origin xyz="-0.0887 -2.025 1"/><geometry><box size="3.9225 0.05 2"/></geometry></collision>
    <collision name="left_wall"><origin xyz="-0.0887 3.025 1"/><geometry><box size="3.9225 0.05 2"/></geometry></collision>
    <collision name="front_wall"><origin xyz="-2.025 0.5 1"/><geometry><box size="0.05 5 2"/></geometry></collision>
  </link>

  <joint name="sink_area_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="sink_area"/>
    <origin xyz="1.535 0.29 0.415" rpy="0 0 0"/>
  </joint>

  <!-- The sink counter cabinet, under its top. -->
  <link name="sink_area">
    <visual name="sink_area_body"><origin xyz="0.01 0 0"/><geometry><box size="0.555 1.6 0.83"/></geometry><material name="wood"/></visual>
    <collision name="sink_area_body"><origin xyz="0.01 0 0"/><geometry><box size="0.555 1.6 0.83"/></geometry></collision>
  </link>

  <joint name="iai_kitchen_sink_area_counter_top_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="iai_kitchen_sink_area_counter_top"/>
    <origin xyz="1.535 0.29 0.84" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- The sink counter top (a CounterTop): 0.575 x 1.6 m, its surface at z 0.85. -->
  <link name="iai_kitchen_sink_area_counter_top">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.575 1.6 0.02"/></geometry><material name="counter_top"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.575 1.6 0.02"/></geometry></collision>
  </link>

  <joint name="sink_area_sink_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="sink_area_sink"/>
    <origin xyz="1.53 -0.18 0.851" rpy="0 0 0"/>
  </joint>

  <!-- The sink basin, drawn on the counter top. -->
  <link name="sink_area_sink">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.4 0.5 0.002"/></geometry><material name="steel"/></visual>
  </link>

  <joint name="sink_area_left_upper_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="sink_area_left_upper_drawer_main"/>
    <origin xyz="1.525 0.89 0.755" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="sink_area_left_upper_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.12"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.2875 0 0.02"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.0175 0 -0.03"/><geometry><box size="0.48 0.34 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.06"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.06"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.06"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.12"/></geometry></collision>
    <collision name="handle"><origin xyz="0.2875 0 0.02"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.0175 0 -0.03"/><geometry><box size="0.48 0.34 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.06"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.06"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.06"/></geometry></collision>
  </link>

  <joint name="sink_area_left_middle_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="sink_area_left_middle_drawer_main"/>
    <origin xyz="1.525 0.89 0.53" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="sink_area_left_middle_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.3"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.2875 0 0.11"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.0175 0 -0.12"/><geometry><box size="0.48 0.34 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.24"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.3"/></geometry></collision>
    <collision name="handle"><origin xyz="0.2875 0 0.11"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.0175 0 -0.12"/><geometry><box size="0.48 0.34 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.24"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry></collision>
  </link>

  <joint name="sink_area_left_bottom_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="sink_area_left_bottom_drawer_main"/>
    <origin xyz="1.525 0.89 0.23" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="sink_area_left_bottom_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.3"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.2875 0 0.11"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.0175 0 -0.12"/><geometry><box size="0.48 0.34 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.24"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.38 0.3"/></geometry></collision>
    <collision name="handle"><origin xyz="0.2875 0 0.11"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.0175 0 -0.12"/><geometry><box size="0.48 0.34 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.34 0.24"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.0175 0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.0175 -0.165 0"/><geometry><box size="0.48 0.01 0.24"/></geometry></collision>
  </link>

  <joint name="oven_area_area_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="oven_area_area"/>
    <origin xyz="1.515 1.92 0.415" rpy="0 0 0"/>
  </joint>

  <!-- The oven area: a cabinet with the oven's door in its front. -->
  <link name="oven_area_area">
    <visual name="oven_area_body"><origin xyz="0.03 0 0"/><geometry><box size="0.555 1.66 0.83"/></geometry><material name="wood"/></visual>
    <visual name="oven_door"><origin xyz="-0.2575 0 -0.015"/><geometry><box size="0.02 0.6 0.6"/></geometry><material name="black"/></visual>
    <collision name="oven_area_body"><origin xyz="0.03 0 0"/><geometry><box size="0.555 1.66 0.83"/></geometry></collision>
    <collision name="oven_door"><origin xyz="-0.2575 0 -0.015"/><geometry><box size="0.02 0.6 0.6"/></geometry></collision>
  </link>

  <joint name="oven_area_counter_top_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="oven_area_counter_top"/>
    <origin xyz="1.535 1.92 0.84" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- The oven area's counter top (a CounterTop), level with the sink counter. -->
  <link name="oven_area_counter_top">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.575 1.66 0.02"/></geometry><material name="counter_top"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.575 1.66 0.02"/></geometry></collision>
  </link>

  <joint name="oven_area_area_right_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="oven_area_area_right_drawer_main"/>
    <origin xyz="1.525 2.49 0.755" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="oven_area_area_right_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.46 0.12"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.2875 0 0.02"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.0175 0 -0.03"/><geometry><box size="0.48 0.42 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.42 0.06"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.0175 0.205 0"/><geometry><box size="0.48 0.01 0.06"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.0175 -0.205 0"/><geometry><box size="0.48 0.01 0.06"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.2675 0 0"/><geometry><box size="0.02 0.46 0.12"/></geometry></collision>
    <collision name="handle"><origin xyz="0.2875 0 0.02"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.0175 0 -0.03"/><geometry><box size="0.48 0.42 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.2225 0 0"/><geometry><box size="0.01 0.42 0.06"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.0175 0.205 0"/><geometry><box size="0.48 0.01 0.06"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.0175 -0.205 0"/><geometry><box size="0.48 0.01 0.06"/></geometry></collision>
  </link>

  <joint name="kitchen_island_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="kitchen_island"/>
    <origin xyz="-1.068 1.719 0.4105" rpy="0 0 0"/>
  </joint>

  <!-- The kitchen island's cabinet. -->
  <link name="kitchen_island">
    <visual name="kitchen_island_body"><origin xyz="0 0 0"/><geometry><box size="0.76 2.45 0.821"/></geometry><material name="wood"/></visual>
    <collision name="kitchen_island_body"><origin xyz="0 0 0"/><geometry><box size="0.76 2.45 0.821"/></geometry></collision>
  </link>

  <joint name="kitchen_island_surface_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="kitchen_island_surface"/>
    <origin xyz="-1.068 1.719 0.841" rpy="0 0 0"/>
  </joint>

  <!-- The kitchen island's surface (a CounterTop): 0.8 x 2.45 m, its top at z 0.861. -->
  <link name="kitchen_island_surface">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.8 2.45 0.04"/></geometry><material name="counter_top"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.8 2.45 0.04"/></geometry></collision>
  </link>

  <joint name="kitchen_island_left_upper_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="kitchen_island_left_upper_drawer_main"/>
    <origin xyz="-1.065 0.919 0.7" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="kitchen_island_left_upper_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry></collision>
    <collision name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
  </link>

  <joint name="kitchen_island_middle_upper_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="kitchen_island_middle_upper_drawer_main"/>
    <origin xyz="-1.065 1.719 0.7" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="kitchen_island_middle_upper_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry></collision>
    <collision name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
  </link>

  <joint name="kitchen_island_right_upper_drawer_main_joint" type="prismatic">
    <parent link="iai_kitchen_root"/>
    <child link="kitchen_island_right_upper_drawer_main"/>
    <origin xyz="-1.065 2.519 0.7" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.48" effort="100" velocity="0.5"/>
  </joint>

  <!-- A drawer, sliding out towards the corridor. -->
  <link name="kitchen_island_right_upper_drawer_main">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry><material name="steel"/></visual>
    <visual name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry><material name="white"/></visual>
    <visual name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry><material name="white"/></visual>
    <collision name="front"><origin xyz="0.387 0 0"/><geometry><box size="0.02 0.76 0.16"/></geometry></collision>
    <collision name="handle"><origin xyz="0.407 0 0.04"/><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
    <collision name="bottom"><origin xyz="0.137 0 -0.05"/><geometry><box size="0.48 0.72 0.01"/></geometry></collision>
    <collision name="back"><origin xyz="-0.103 0 0"/><geometry><box size="0.01 0.72 0.1"/></geometry></collision>
    <collision name="left_side"><origin xyz="0.137 0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
    <collision name="right_side"><origin xyz="0.137 -0.355 0"/><geometry><box size="0.48 0.01 0.1"/></geometry></collision>
  </link>

  <joint name="iai_fridge_main_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="iai_fridge_main"/>
    <origin xyz="1.535 -1.04 0.74" rpy="0 0 0"/>
  </joint>

  <!-- The fridge: a hollow box open at the front (x 1.2475), inside x 1.25 to 1.78, y -1.30 to -0.78, z 0.04 to 1.44. -->
  <link name="iai_fridge_main">
    <visual name="back"><origin xyz="0.2675 0 0"/><geometry><box size="0.04 0.6 1.48"/></geometry><material name="white"/></visual>
    <visual name="left_side"><origin xyz="-0.02 0.28 0"/><geometry><box size="0.535 0.04 1.48"/></geometry><material name="white"/></visual>
    <visual name="right_side"><origin xyz="-0.02 -0.28 0"/><geometry><box size="0.535 0.04 1.48"/></geometry><material name="white"/></visual>
    <visual name="floor"><origin xyz="-0.02 0 -0.72"/><geometry><box size="0.535 0.52 0.04"/></geometry><material name="white"/></visual>
    <visual name="top"><origin xyz="-0.02 0 0.72"/><geometry><box size="0.535 0.52 0.04"/></geometry><material name="white"/></visual>
    <collision name="back"><origin xyz="0.2675 0 0"/><geometry><box size="0.04 0.6 1.48"/></geometry></collision>
    <collision name="left_side"><origin xyz="-0.02 0.28 0"/><geometry><box size="0.535 0.04 1.48"/></geometry></collision>
    <collision name="right_side"><origin xyz="-0.02 -0.28 0"/><geometry><box size="0.535 0.04 1.48"/></geometry></collision>
    <collision name="floor"><origin xyz="-0.02 0 -0.72"/><geometry><box size="0.535 0.52 0.04"/></geometry></collision>
    <collision name="top"><origin xyz="-0.02 0 0.72"/><geometry><box size="0.535 0.52 0.04"/></geometry></collision>
  </link>

  <joint name="iai_fridge_bottom_shelf_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="iai_fridge_bottom_shelf"/>
    <origin xyz="1.515 -1.04 0.39" rpy="0 0 0"/>
  </joint>

  <!-- A fridge shelf, its top at z 0.4. -->
  <link name="iai_fridge_bottom_shelf">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry></collision>
  </link>

  <joint name="iai_fridge_middle_shelf_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="iai_fridge_middle_shelf"/>
    <origin xyz="1.515 -1.04 0.79" rpy="0 0 0"/>
  </joint>

  <!-- A fridge shelf, its top at z 0.8. -->
  <link name="iai_fridge_middle_shelf">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry></collision>
  </link>

  <joint name="iai_fridge_top_shelf_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="iai_fridge_top_shelf"/>
    <origin xyz="1.515 -1.04 1.14" rpy="0 0 0"/>
  </joint>

  <!-- A fridge shelf, its top at z 1.15. -->
  <link name="iai_fridge_top_shelf">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.5 0.52 0.02"/></geometry></collision>
  </link>

  <joint name="iai_fridge_door_joint" type="revolute">
    <parent link="iai_kitchen_root"/>
    <child link="iai_fridge_door"/>
    <origin xyz="1.245 -1.34 0.985" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="100" velocity="0.5"/>
  </joint>

  <!-- The fridge door: hinged at its -y edge, opening (0 to pi/2) into the corridor. -->
  <link name="iai_fridge_door">
    <inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="-0.02 0.3 -0.245"/><geometry><box size="0.04 0.6 1.46"/></geometry><material name="white"/></visual>
    <visual name="handle"><origin xyz="-0.055 0.54 0"/><geometry><box size="0.03 0.03 0.3"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="-0.02 0.3 -0.245"/><geometry><box size="0.04 0.6 1.46"/></geometry></collision>
    <collision name="handle"><origin xyz="-0.055 0.54 0"/><geometry><box size="0.03 0.03 0.3"/></geometry></collision>
  </link>

  <joint name="iai_fridge_door_handle_joint" type="fixed">
    <parent link="iai_fridge_door"/>
    <child link="iai_fridge_door_handle"/>
    <origin xyz="-0.055 0.54 0" rpy="0 0 0"/>
  </joint>

  <!-- The handle's frame, for grasping the door. -->
  <link name="iai_fridge_door_handle">
  </link>

  <joint name="table_area_main_joint" type="fixed">
    <parent link="iai_kitchen_root"/>
    <child link="table_area_main"/>
    <origin xyz="-1.4 -1.05 0" rpy="0 0 0"/>
  </joint>

  <!-- The dining table: 0.8 x 1.0 m, its top at z 0.75. -->
  <link name="table_area_main">
    <visual name="table_top"><origin xyz="0 0 0.735"/><geometry><box size="0.8 1 0.03"/></geometry><material name="wood"/></visual>
    <visual><origin xyz="-0.36 -0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry><material name="wood"/></visual>
    <visual><origin xyz="-0.36 0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry><material name="wood"/></visual>
    <visual><origin xyz="0.36 -0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry><material name="wood"/></visual>
    <visual><origin xyz="0.36 0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry><material name="wood"/></visual>
    <collision name="table_top"><origin xyz="0 0 0.735"/><geometry><box size="0.8 1 0.03"/></geometry></collision>
    <collision><origin xyz="-0.36 -0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry></collision>
    <collision><origin xyz="-0.36 0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry></collision>
    <collision><origin xyz="0.36 -0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry></collision>
    <collision><origin xyz="0.36 0.46 0.36"/><geometry><box size="0.05 0.05 0.72"/></geometry></collision>
  </link>

</robot>
