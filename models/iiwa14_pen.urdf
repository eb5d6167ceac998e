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
    <collision>
      <origin xyz="0 0 0.0787" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1575"/></geometry>
    </collision>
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
    <collision>
      <origin xyz="0 0 0.101" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2025"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.570796326794897 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.4835298641951802" effort="320"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="6.35"/>
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.0304"/>
    </inertial>
    <visual>
      <origin xyz="0 0.102 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2045"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.102 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2045"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.570796326794897 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.7453292519943295" effort="176"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.108" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2155"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.108" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2155"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.3089969389957472" effort="176"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.0164"/>
    </inertial>
    <visual>
      <origin xyz="0 0.092 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1845"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.092 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1845"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.570796326794897 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.2689280275926285" effort="110"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.108" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2155"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.108" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2155"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.356194490192345" effort="40"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0 0.040 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.055" length="0.081"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.040 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.055" length="0.081"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.570796326794897 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" velocity="2.356194490192345" effort="40"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.045"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.045"/></geometry>
    </collision>
  </link>
  <!-- Touch pneumatic media flange: 26 mm on the bare flange face (link 7, z = 0.045) -->
  <joint name="media_flange_mount" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="media_flange"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="media_flange">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="1.97e-4" ixy="0" ixz="0" iyy="1.97e-4" iyz="0" izz="3.54e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.026"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.026"/></geometry>
    </collision>
  </link>
  <!-- 3D-printed pen holder, 80 mm long -->
  <joint name="pen_holder_mount" type="fixed">
    <parent link="media_flange"/>
    <child link="pen_holder"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="pen_holder">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="3.54e-5" ixy="0" ixz="0" iyy="3.54e-5" iyz="0" izz="6.75e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
      <material name="flange_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </collision>
  </link>
  <!-- marker pen, 120 mm, its felt tip 25 mm beyond the holder -->
  <joint name="marker_mount" type="fixed">
    <parent link="pen_holder"/>
    <child link="marker"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="marker">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.83e-5" ixy="0" ixz="0" iyy="1.83e-5" iyz="0" izz="6.1e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0925" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.025"/></geometry>
      <material name="marker_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0925" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.025"/></geometry>
    </collision>
  </link>
  <!-- tool centre point: the pen tip, z along the pen (pointing out of the flange) -->
  <joint name="pen_tip_frame" type="fixed">
    <parent link="marker"/>
    <child link="pen_tip"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
  </joint>
  <link name="pen_tip"/>

  <!-- drives: reflected rotor inertia (armature) = mechanicalReduction^2 * rotorInertia -->
  <transmission name="iiwa_transmission_1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_1"><mechanicalReduction>160</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_2"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_2"><mechanicalReduction>160</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_3">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_3"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_3"><mechanicalReduction>160</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_4">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_4"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_4"><mechanicalReduction>160</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_5">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_5"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_5"><mechanicalReduction>100</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_6">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_6"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_6"><mechanicalReduction>160</mechanicalReduction><rotorInertia>4.54e-05</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_7">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_7"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_7"><mechanicalReduction>160</mechanicalReduction><rotorInertia>4.54e-05</rotorInertia></actuator>
  </transmission>
</robot>
