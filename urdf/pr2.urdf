<?xml version="1.0"?>
<!-- pr2.urdf -- the PR2 of cram-xform: the real kinematic chain of the PR2
     (joint origins, axes and limits of the public pr2_description), with
     collision geometry made of primitives that wrap the real links closely.

     The root is base_footprint, on the floor under the base's centre; the world
     sets the base pose (the base is omnidirectional).  Each gripper is driven by
     one variable, *_gripper_joint, the opening between the finger tips in metres
     (0 closed, 0.09 fully open); the finger joints mimic it (6.0889 rad per metre:
     0.548 rad at 0.09 m).  Links that are not adjacent in the tree have
     geometry that does not overlap at the zero and parked configurations. -->
<robot name="pr2">
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="blue"><color rgba="0.2 0.35 0.75 1"/></material>
  <material name="black"><color rgba="0.08 0.08 0.08 1"/></material>

  <!-- The base: 0.668 m square, its top 0.321 m above the floor. -->
  <link name="base_footprint"/>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="-0.06 0 0.1"/>
      <mass value="116"/>
      <inertia ixx="5.1835" ixy="0" ixz="0" iyy="5.1835" iyz="0" izz="8.627"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.668 0.668 0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.668 0.668 0.3"/></geometry>
    </collision>
  </link>

  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_laser_link"/>
    <origin xyz="0.275 0 0.252" rpy="0 0 0"/>
  </joint>

  <link name="base_laser_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.04"/></geometry>
    </collision>
  </link>

  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.33" effort="10000" velocity="0.013"/>
  </joint>

  <!-- The torso: the spine column that slides into the base, and the head mount above the shoulders. -->
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="-0.1 0 -0.09"/>
      <mass value="36.449"/>
      <inertia ixx="2.14928" ixy="0" ixz="0" iyy="2.14928" iyz="0" izz="0.410659"/>
    </inertial>
    <visual>
      <origin xyz="-0.07 0 -0.35" rpy="0 0 0"/>
      <geometry><box size="0.26 0.26 0.8"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="-0.07 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.3"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.07 0 -0.35" rpy="0 0 0"/>
      <geometry><box size="0.26 0.26 0.8"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.07 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.3"/></geometry>
    </collision>
  </link>

  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" effort="2.645" velocity="6"/>
  </joint>

  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="6.339"/>
      <inertia ixx="0.0137345" ixy="0" ixz="0" iyy="0.0137345" iyz="0" izz="0.0207074"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 -0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 -0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.471238" upper="1.39626" effort="15" velocity="5"/>
  </joint>

  <!-- The head; its front face stays behind the cameras (0.068 m ahead of the tilt axis). -->
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="-0.04 0 0.06"/>
      <mass value="4.479"/>
      <inertia ixx="0.0431477" ixy="0" ixz="0" iyy="0.0244852" iyz="0" izz="0.0485225"/>
    </inertial>
    <visual>
      <origin xyz="-0.045 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.16"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.045 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.16"/></geometry>
    </collision>
  </link>

  <joint name="head_plate_frame_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_plate_frame"/>
    <origin xyz="0.0232 0 0.0645" rpy="0 0 0"/>
  </joint>

  <link name="head_plate_frame">
  </link>

  <joint name="sensor_mount_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="sensor_mount_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="sensor_mount_link">
  </link>

  <joint name="double_stereo_frame_joint" type="fixed">
    <parent link="sensor_mount_link"/>
    <child link="double_stereo_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="double_stereo_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.12 0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.12 0.05"/></geometry>
    </collision>
  </link>

  <joint name="wide_stereo_frame_joint" type="fixed">
    <parent link="double_stereo_link"/>
    <child link="wide_stereo_link"/>
    <origin xyz="0.045 0.03 0.0501" rpy="0 0 0"/>
  </joint>

  <link name="wide_stereo_link">
  </link>

  <joint name="wide_stereo_optical_frame_joint" type="fixed">
    <parent link="wide_stereo_link"/>
    <child link="wide_stereo_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>

  <link name="wide_stereo_optical_frame">
  </link>

  <!-- The left arm: shoulder at y +0.188 m from the torso, 0.1 m to the lift axis, 0.4 m upper arm, 0.321 m forearm, 0.18 m from the wrist to the tool frame. -->
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="l_shoulder_pan_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7146" upper="2.2854" effort="30" velocity="2.088"/>
  </joint>

  <link name="l_shoulder_pan_link">
    <inertial>
      <origin xyz="-0.0012 0.0247 -0.0991"/>
      <mass value="25.7993"/>
      <inertia ixx="0.200375" ixy="0" ixz="0" iyy="0.200375" iyz="0" izz="0.110077"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.26"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.26"/></geometry>
    </collision>
  </link>

  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/>
    <child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>

  <link name="l_shoulder_lift_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.7499"/>
      <inertia ixx="0.0103121" ixy="0" ixz="0" iyy="0.0103121" iyz="0" izz="0.0103121"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>

  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/>
    <child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>

  <link name="l_upper_arm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="l_upper_arm_joint" type="fixed">
    <parent link="l_upper_arm_roll_link"/>
    <child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="l_upper_arm_link">
    <inertial>
      <origin xyz="0.21 0 -0.01"/>
      <mass value="6.01769"/>
      <inertia ixx="0.0144425" ixy="0" ixz="0" iyy="0.0523539" iyz="0" izz="0.0523539"/>
    </inertial>
    <visual>
      <origin xyz="0.215 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.25"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.215 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.25"/></geometry>
    </collision>
  </link>

  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_link"/>
    <child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>

  <link name="l_elbow_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.90327"/>
      <inertia ixx="0.00383826" ixy="0" ixz="0" iyy="0.00383826" iyz="0" izz="0.00383826"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>

  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/>
    <child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>

  <link name="l_forearm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="l_forearm_joint" type="fixed">
    <parent link="l_forearm_roll_link"/>
    <child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="l_forearm_link">
    <inertial>
      <origin xyz="0.18 0 0"/>
      <mass value="2.68968"/>
      <inertia ixx="0.0044828" ixy="0" ixz="0" iyy="0.0130898" iyz="0" izz="0.0130898"/>
    </inertial>
    <visual>
      <origin xyz="0.165 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.048" length="0.2"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.165 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.048" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_link"/>
    <child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" effort="10" velocity="3.078"/>
  </joint>

  <link name="l_wrist_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.61402"/>
      <inertia ixx="0.00050145" ixy="0" ixz="0" iyy="0.00050145" iyz="0" izz="0.00050145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>

  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/>
    <child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>

  <link name="l_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="l_gripper_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/>
    <child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="l_gripper_palm_link">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="0.58007"/>
      <inertia ixx="0.000392756" ixy="0" ixz="0" iyy="0.000294869" iyz="0" izz="0.000445929"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.075 0.05"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.075 0.05"/></geometry>
    </collision>
  </link>

  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>

  <link name="l_gripper_tool_frame">
  </link>

  <joint name="l_gripper_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_finger_tip_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.09" effort="1000" velocity="0.2"/>
  </joint>

  <link name="l_gripper_l_finger_tip_frame">
  </link>

  <joint name="l_gripper_l_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="l_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="l_gripper_l_finger_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="1.33012e-05" ixy="0" ixz="0" iyy="0.000100986" iyz="0" izz="9.49922e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.048 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.048 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
    </collision>
  </link>

  <joint name="l_gripper_l_finger_tip_joint" type="revolute">
    <parent link="l_gripper_l_finger_link"/>
    <child link="l_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="l_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="l_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="2.6514e-06" ixy="0" ixz="0" iyy="8.01312e-06" iyz="0" izz="6.42228e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.02 -0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
    </collision>
  </link>

  <joint name="l_gripper_r_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="l_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="l_gripper_r_finger_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="1.33012e-05" ixy="0" ixz="0" iyy="0.000100986" iyz="0" izz="9.49922e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.048 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.048 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
    </collision>
  </link>

  <joint name="l_gripper_r_finger_tip_joint" type="revolute">
    <parent link="l_gripper_r_finger_link"/>
    <child link="l_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="l_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="l_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="2.6514e-06" ixy="0" ixz="0" iyy="8.01312e-06" iyz="0" izz="6.42228e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.02 0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
    </collision>
  </link>

  <!-- The right arm: shoulder at y -0.188 m from the torso, 0.1 m to the lift axis, 0.4 m upper arm, 0.321 m forearm, 0.18 m from the wrist to the tool frame. -->
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2854" upper="0.7146" effort="30" velocity="2.088"/>
  </joint>

  <link name="r_shoulder_pan_link">
    <inertial>
      <origin xyz="-0.0012 0.0247 -0.0991"/>
      <mass value="25.7993"/>
      <inertia ixx="0.200375" ixy="0" ixz="0" iyy="0.200375" iyz="0" izz="0.110077"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.26"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.26"/></geometry>
    </collision>
  </link>

  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/>
    <child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>

  <link name="r_shoulder_lift_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.7499"/>
      <inertia ixx="0.0103121" ixy="0" ixz="0" iyy="0.0103121" iyz="0" izz="0.0103121"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>

  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/>
    <child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>

  <link name="r_upper_arm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="r_upper_arm_link">
    <inertial>
      <origin xyz="0.21 0 -0.01"/>
      <mass value="6.01769"/>
      <inertia ixx="0.0144425" ixy="0" ixz="0" iyy="0.0523539" iyz="0" izz="0.0523539"/>
    </inertial>
    <visual>
      <origin xyz="0.215 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.25"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.215 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.25"/></geometry>
    </collision>
  </link>

  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/>
    <child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>

  <link name="r_elbow_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.90327"/>
      <inertia ixx="0.00383826" ixy="0" ixz="0" iyy="0.00383826" iyz="0" izz="0.00383826"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>

  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/>
    <child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>

  <link name="r_forearm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="r_forearm_link">
    <inertial>
      <origin xyz="0.18 0 0"/>
      <mass value="2.68968"/>
      <inertia ixx="0.0044828" ixy="0" ixz="0" iyy="0.0130898" iyz="0" izz="0.0130898"/>
    </inertial>
    <visual>
      <origin xyz="0.165 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.048" length="0.2"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.165 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.048" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" effort="10" velocity="3.078"/>
  </joint>

  <link name="r_wrist_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.61402"/>
      <inertia ixx="0.00050145" ixy="0" ixz="0" iyy="0.00050145" iyz="0" izz="0.00050145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>

  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>

  <link name="r_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.16667e-05" ixy="0" ixz="0" iyy="4.16667e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
  </link>

  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="r_gripper_palm_link">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="0.58007"/>
      <inertia ixx="0.000392756" ixy="0" ixz="0" iyy="0.000294869" iyz="0" izz="0.000445929"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.075 0.05"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.075 0.05"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>

  <link name="r_gripper_tool_frame">
  </link>

  <joint name="r_gripper_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_tip_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.09" effort="1000" velocity="0.2"/>
  </joint>

  <link name="r_gripper_l_finger_tip_frame">
  </link>

  <joint name="r_gripper_l_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="r_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="r_gripper_l_finger_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="1.33012e-05" ixy="0" ixz="0" iyy="0.000100986" iyz="0" izz="9.49922e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.048 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.048 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_l_finger_tip_joint" type="revolute">
    <parent link="r_gripper_l_finger_link"/>
    <child link="r_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="r_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="r_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="2.6514e-06" ixy="0" ixz="0" iyy="8.01312e-06" iyz="0" izz="6.42228e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.02 -0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_r_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="r_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="r_gripper_r_finger_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.17126"/>
      <inertia ixx="1.33012e-05" ixy="0" ixz="0" iyy="0.000100986" iyz="0" izz="9.49922e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.048 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0.048 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.016 0.026"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_r_finger_tip_joint" type="revolute">
    <parent link="r_gripper_r_finger_link"/>
    <child link="r_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.548" effort="1000" velocity="0.5"/>
    <mimic joint="r_gripper_joint" multiplier="6.0889" offset="0"/>
  </joint>

  <link name="r_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.04419"/>
      <inertia ixx="2.6514e-06" ixy="0" ixz="0" iyy="8.01312e-06" iyz="0" izz="6.42228e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0.02 0.006 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.024"/></geometry>
    </collision>
  </link>

</robot>
