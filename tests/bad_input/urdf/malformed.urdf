<?xml version="1.0"?>
<!-- KUKA LBR iiwa 14 R820 with a Touch pneumatic media flange, an 80 mm pen holder and a marker pen.
     Written for this testbed from public figures: see README.md, "The robot model", for the provenance
     of every number (kinematics and limits: the KUKA datasheet as quoted by Drake; inertias: Drake's
     iiwa14 URDF, final version; rotor inertias: Drake's estimates; tool: our own estimates).
     World = robot base frame, z up. The tool frame is the link pen_tip. -->
<robot name="iiwa14_pen">
  <material name="iiwa_grey"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="iiwa_orange"><color rgba="0.95 0.45 0.1 1"/></material>
  <material name="flange_black"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="marker_blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0787" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1575"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.4835298641951802" effort="320"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0" izz="0.0123"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.101" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2025"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <paren