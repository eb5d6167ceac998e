<?xml version="1.0"?>
<!-- KUKA LBR iiwa 7 R800 with a Touch pneumatic media flange, an 80 mm pen holder and a marker pen.
     Written for this testbed from public figures, in the structure and conventions of iiwa14_pen.urdf;
     no model file was copied. World = robot base frame, z up. The tool frame is the link pen_tip.
     Sources of every figure:
     - Kinematics: KUKA datasheet, 0.34 / 0.40 / 0.40 / 0.126 m between the axes (base to A2, A2 to A4,
       A4 to A6, A6 to the bare flange). Joint origins 0.15, 0.19, 0.21, 0.19, 0.21, 0.19, 0.081 m as in
       the ROS iiwa_stack iiwa7.xacro (IFL-CAMP/iiwa_stack, iiwa_description/urdf/iiwa7.xacro), bare
       flange 0.045 m beyond joint 7 (same file), which gives the datasheet's figures exactly. iiwa_stack
       also offsets joints 6 and 7 by 0.0607 m along axis 6 (they cancel; a shift along an axis is no
       kinematic change); here, as in Drake's models and iiwa14_pen.urdf, axis 6 sits on the centre line.
       Drake's iiwa7 SDF puts the link frames at its mesh origins instead (axes 2, 4, 6 at 0.3405, 0.74,
       1.1395 m, flange at 1.265 m: within 0.5 mm of the datasheet). Joint axes at q = 0, rpy of the joint
       frames: as iiwa14_pen.urdf (+z, +y, +z, -y, +z, +y, +z).
     - Limits: KUKA datasheet for the LBR iiwa 7 R800, as in epfl-lasa/iiwa_ros iiwa7.xacro: ranges
       +-170, 120, 170, 120, 170, 120, 175 deg; speeds 98, 98, 100, 130, 140, 180, 180 deg/s; torques
       176, 176, 110, 110, 110, 40, 40 N m.
     - Inertias: Drake's iiwa7 model (RobotLocomotion/drake, manipulation/models/iiwa_description/iiwa7/
       iiwa7_no_collision.sdf, the set of the 2018 overhaul; masses 2.7025, 2.7258, 3.175, 2.73, 1.69,
       1.8, 0.4 kg for links 1-7, base 3.863 kg), with two changes of ours: (a) the centres of mass are
       moved from Drake's link frames (at the mesh origins, see above) to these joint frames: +7.5 mm (link 1),
       +0.5 mm (2), -25.5 mm (3), -26 mm (5), -0.5 mm (6), -1 mm (7) along the chain; (b) links 2 and 4
       have iyy and izz swapped (the small moment about the link's long axis, y), the correction Drake
       made to the same links of its iiwa14 in 2023 (drake PR 19830). Drake revised its iiwa7 inertias
       later in 2023 (PR 20420); those figures were not available to us. No identified set exists
       (KUKA does not publish one): treat these as approximate.
     - Rotor inertia (MuJoCo armature): our estimate by drive size, from Drake's iiwa14 estimates
       (iiwa14_pen.urdf): the iiwa 7's 176 N m drives (A1, A2) as the iiwa 14's 176 N m drives (A3, A4):
       160^2 x 1.321e-4 = 3.38 kg m^2; its 110 N m drives (A3-A5) as the iiwa 14's A5: 100^2 x 1.321e-4
       = 1.32; its 40 N m drives (A6, A7) as the iiwa 14's: 160^2 x 4.54e-5 = 1.16. An estimate, not a
       measured value (Drake's own 2023 iiwa7 figure, 160^2 x 1.737e-4 = 4.45 kg m^2 on at least one
       axis, is about 30 % higher).
     - Drive friction: viscous 0.5 N m s/rad (the iiwa_stack and Drake value), Coulomb 0.3 N m (our
       choice), as iiwa14_pen.urdf.
     - Tool: the same media flange, pen holder and marker pen as iiwa14_pen.urdf (our estimates): the
       tool frame pen_tip is 0.131 m beyond the bare flange (0.257 m from axis 6).
     - Visuals: primitive cylinders (no meshes). -->
<robot name="iiwa7_pen">
  <material name="iiwa_grey"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="iiwa_orange"><color rgba="0.95 0.45 0.1 1"/></material>
  <material name="flange_black"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="marker_blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="-0.013 0 0.07" rpy="0 0 0"/>
      <mass value="3.863"/>
      <inertia ixx="0.0141" ixy="0" ixz="0" iyy="0.0171" iyz="0" izz="0.0178"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.710422666954443" effort="176"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 -0.0347 0.1205" rpy="0 0 0"/>
      <mass value="2.7025"/>
      <inertia ixx="0.0171" ixy="0" ixz="0" iyy="0.0163" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.19" rpy="1.570796326794897 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.710422666954443" effort="176"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0 0.0673 0.0344" rpy="0 0 0"/>
      <mass value="2.7258"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0162"/>
    </inertial>
    <visual>
      <origin xyz="0 0.105 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.105 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.21 0" rpy="1.570796326794897 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.7453292519943295" effort="110"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0.0296 0.101" rpy="0 0 0"/>
      <mass value="3.175"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.19"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.19" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.2689280275926285" effort="110"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="2.73"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0162"/>
    </inertial>
    <visual>
      <origin xyz="0 0.105 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.055" length="0.21"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.105 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.055" length="0.21"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.21 0" rpy="-1.570796326794897 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.443460952792061" effort="110"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0.0001 0.021 0.05" rpy="0 0 0"/>
      <mass value="1.69"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
      <material name="iiwa_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.19" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="3.141592653589793" effort="40"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0.0021 0.0005" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0051" ixy="0" ixz="0" iyy="0.0049" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0405 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.05" length="0.081"/></geometry>
      <material name="iiwa_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.0405 0" rpy="1.570796326794897 0 0"/>
      <geometry><cylinder radius="0.05" length="0.081"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.570796326794897 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" velocity="3.141592653589793" effort="40"/>
    <dynamics damping="0.5" friction="0.3"/>
  </joint>
  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.0284" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0005"/>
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

  <!-- drives: reflected rotor inertia (armature) = mechanicalReduction^2 * rotorInertia
       (our estimate by drive size, see the header) -->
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
    <actuator name="iiwa_motor_3"><mechanicalReduction>100</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
  </transmission>
  <transmission name="iiwa_transmission_4">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="iiwa_joint_4"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="iiwa_motor_4"><mechanicalReduction>100</mechanicalReduction><rotorInertia>0.0001321</rotorInertia></actuator>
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
