<?xml version="1.0"?>
<!--
  four-finger: a Wonik Allegro Hand v4 (right hand) -like model, our own simplified version.
  Written from the numbers in /work/shared/HANDS.md section 5 (source ids A1..A4); no URDF,
  xacro or mesh was copied. Boxes for the palm and links, spheres for the fingertips.

  Root link `palm`: origin at the centre of the palm's front face (the side the fingers curl
  towards), z = approach (the palm normal, out of the palm towards the object), x = along the
  palm's long axis towards the fingers, y = across the palm; index at y = -0.0435, ring at
  +0.0435, thumb on the index side (-y) behind the palm face: seen from the object, fingers
  up, the thumb is on the right, as on a right hand. The palm box spans x -0.0475..0.0475,
  y -0.0565..0.0565, z -0.0408..0. The wrist flange is the palm's bottom face (x = -0.0475).
  This frame is A1's frame turned: x_P = z_A1, y_P = -y_A1, z_P = x_A1, shifted to the palm face.

  Finger link frames are as in A1: z along the finger, +x = the flexion (palmar) side, flexion
  joints about +y, so positive flexion curls the finger towards +z of the palm. joint _0 of
  index / middle / ring turns about the finger's own base axis (A1 axis 0 0 1): it swings a
  flexed finger sideways (ab/adduction). Limits are A1's with its 0.1 rad safety margin
  (identical to A3). Efforts are the v4 driver's torque caps (A2 PWM cap / 1200 PWM per N m),
  not the motors' ~0.7 N m peak (A4, second-hand). velocity 7 rad/s is A1's placeholder.
  Fingertips: sphere r 0.012 in a tip link on a fixed joint (A1 link_3_tip / link_15_tip).
-->
<robot name="four-finger">
  <material name="palm"><color rgba="0.2 0.2 0.2 1"/></material>
  <material name="link"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="tip"><color rgba="0.9 0.9 0.9 1"/></material>
  <!-- palm, 0.4154 kg (A1); front face z = 0 -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 -0.0204" rpy="0 0 0"/>
      <mass value="0.4154"/>
      <inertia ixx="4.996e-04" ixy="0" ixz="0" iyy="3.700e-04" iyz="0" izz="7.544e-04"/>
    </inertial>
    <!-- palm: 0.095 (finger direction) x 0.113 x 0.0408 thick (A1 palm box 0.0408 x 0.1130 x 0.095) -->
    <visual name="palm">
      <origin xyz="0 0 -0.0204" rpy="0 0 0"/>
      <geometry><box size="0.095 0.113 0.0408"/></geometry>
      <material name="palm"/>
    </visual>
    <collision name="palm">
      <origin xyz="0 0 -0.0204" rpy="0 0 0"/>
      <geometry><box size="0.095 0.113 0.0408"/></geometry>
    </collision>
  </link>
  <!-- index link 0 (A1 link_0 of its finger); 0.0119 kg (A1) -->
  <link name="index_link_0">
    <inertial>
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <mass value="0.0119"/>
      <inertia ixx="1.017e-06" ixy="0" ixz="0" iyy="6.477e-07" iyz="0" izz="1.131e-06"/>
    </inertial>
    <!-- index_link_0: 0.0196 x 0.0275 x 0.0164 along z (A1) -->
    <visual name="index_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="index_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <!-- index_0: ab/adduction (turns the finger about its base axis); A1 joint_0..3; effort 0.31 N m (A2 cap) -->
  <joint name="index_0" type="revolute">
    <parent link="palm"/>
    <child link="index_link_0"/>
    <origin xyz="0.045958 -0.0435 -0.0111" rpy="3.054326 -1.570796 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.31" velocity="7"/>
  </joint>
  <!-- index link 1 (A1 link_1 of its finger); 0.065 kg (A1) -->
  <link name="index_link_1">
    <inertial>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <mass value="0.065"/>
      <inertia ixx="1.989e-05" ixy="0" ixz="0" iyy="1.788e-05" iyz="0" izz="6.177e-06"/>
    </inertial>
    <!-- index_link_1: 0.0196 x 0.0275 x 0.054 along z (A1) -->
    <visual name="index_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="index_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <!-- index_1: proximal flexion (MCP); A1 joint_0..3; effort 0.56 N m (A2 cap) -->
  <joint name="index_1" type="revolute">
    <parent link="index_link_0"/>
    <child link="index_link_1"/>
    <origin xyz="0 0 0.0164" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.56" velocity="7"/>
  </joint>
  <!-- index link 2 (A1 link_2 of its finger); 0.0355 kg (A1) -->
  <link name="index_link_2">
    <inertial>
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <mass value="0.0355"/>
      <inertia ixx="6.599e-06" ixy="0" ixz="0" iyy="5.499e-06" iyz="0" izz="3.374e-06"/>
    </inertial>
    <!-- index_link_2: 0.0196 x 0.0275 x 0.0384 along z (A1) -->
    <visual name="index_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="index_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <!-- index_2: middle flexion (PIP); A1 joint_0..3; effort 0.375 N m (A2 cap) -->
  <joint name="index_2" type="revolute">
    <parent link="index_link_1"/>
    <child link="index_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.375" velocity="7"/>
  </joint>
  <!-- index link 3 (A1 link_3 of its finger); 0.0096 kg (A1) -->
  <link name="index_link_3">
    <inertial>
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <mass value="0.0096"/>
      <inertia ixx="1.175e-06" ixy="0" ixz="0" iyy="8.776e-07" iyz="0" izz="9.123e-07"/>
    </inertial>
    <!-- index_link_3: 0.0196 x 0.0275 x 0.0267 along z (A1) -->
    <visual name="index_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="index_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <!-- index_3: distal flexion (DIP); A1 joint_0..3; effort 0.24 N m (A2 cap) -->
  <joint name="index_3" type="revolute">
    <parent link="index_link_2"/>
    <child link="index_link_3"/>
    <origin xyz="0 0 0.0384" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.24" velocity="7"/>
  </joint>
  <!-- index fingertip, 0.0168 kg (A1) -->
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.677e-07" ixy="0" ixz="0" iyy="9.677e-07" iyz="0" izz="9.677e-07"/>
    </inertial>
    <!-- fingertip: sphere r 0.012 (A1) -->
    <visual name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <!-- tip sphere centre 0.0267 past the distal joint; the sphere ends 0.0387 past it (A1) -->
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_link_3"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0267" rpy="0 0 0"/>
  </joint>
  <!-- middle link 0 (A1 link_0 of its finger); 0.0119 kg (A1) -->
  <link name="middle_link_0">
    <inertial>
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <mass value="0.0119"/>
      <inertia ixx="1.017e-06" ixy="0" ixz="0" iyy="6.477e-07" iyz="0" izz="1.131e-06"/>
    </inertial>
    <!-- middle_link_0: 0.0196 x 0.0275 x 0.0164 along z (A1) -->
    <visual name="middle_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="middle_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <!-- middle_0: ab/adduction (turns the finger about its base axis); A1 joint_4..7; effort 0.31 N m (A2 cap) -->
  <joint name="middle_0" type="revolute">
    <parent link="palm"/>
    <child link="middle_link_0"/>
    <origin xyz="0.0482 0 -0.0111" rpy="-3.141593 -1.570796 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.31" velocity="7"/>
  </joint>
  <!-- middle link 1 (A1 link_1 of its finger); 0.065 kg (A1) -->
  <link name="middle_link_1">
    <inertial>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <mass value="0.065"/>
      <inertia ixx="1.989e-05" ixy="0" ixz="0" iyy="1.788e-05" iyz="0" izz="6.177e-06"/>
    </inertial>
    <!-- middle_link_1: 0.0196 x 0.0275 x 0.054 along z (A1) -->
    <visual name="middle_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="middle_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <!-- middle_1: proximal flexion (MCP); A1 joint_4..7; effort 0.56 N m (A2 cap) -->
  <joint name="middle_1" type="revolute">
    <parent link="middle_link_0"/>
    <child link="middle_link_1"/>
    <origin xyz="0 0 0.0164" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.56" velocity="7"/>
  </joint>
  <!-- middle link 2 (A1 link_2 of its finger); 0.0355 kg (A1) -->
  <link name="middle_link_2">
    <inertial>
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <mass value="0.0355"/>
      <inertia ixx="6.599e-06" ixy="0" ixz="0" iyy="5.499e-06" iyz="0" izz="3.374e-06"/>
    </inertial>
    <!-- middle_link_2: 0.0196 x 0.0275 x 0.0384 along z (A1) -->
    <visual name="middle_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="middle_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <!-- middle_2: middle flexion (PIP); A1 joint_4..7; effort 0.375 N m (A2 cap) -->
  <joint name="middle_2" type="revolute">
    <parent link="middle_link_1"/>
    <child link="middle_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.375" velocity="7"/>
  </joint>
  <!-- middle link 3 (A1 link_3 of its finger); 0.0096 kg (A1) -->
  <link name="middle_link_3">
    <inertial>
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <mass value="0.0096"/>
      <inertia ixx="1.175e-06" ixy="0" ixz="0" iyy="8.776e-07" iyz="0" izz="9.123e-07"/>
    </inertial>
    <!-- middle_link_3: 0.0196 x 0.0275 x 0.0267 along z (A1) -->
    <visual name="middle_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="middle_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <!-- middle_3: distal flexion (DIP); A1 joint_4..7; effort 0.24 N m (A2 cap) -->
  <joint name="middle_3" type="revolute">
    <parent link="middle_link_2"/>
    <child link="middle_link_3"/>
    <origin xyz="0 0 0.0384" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.24" velocity="7"/>
  </joint>
  <!-- middle fingertip, 0.0168 kg (A1) -->
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.677e-07" ixy="0" ixz="0" iyy="9.677e-07" iyz="0" izz="9.677e-07"/>
    </inertial>
    <!-- fingertip: sphere r 0.012 (A1) -->
    <visual name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <!-- tip sphere centre 0.0267 past the distal joint; the sphere ends 0.0387 past it (A1) -->
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_link_3"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0267" rpy="0 0 0"/>
  </joint>
  <!-- ring link 0 (A1 link_0 of its finger); 0.0119 kg (A1) -->
  <link name="ring_link_0">
    <inertial>
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <mass value="0.0119"/>
      <inertia ixx="1.017e-06" ixy="0" ixz="0" iyy="6.477e-07" iyz="0" izz="1.131e-06"/>
    </inertial>
    <!-- ring_link_0: 0.0196 x 0.0275 x 0.0164 along z (A1) -->
    <visual name="ring_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="ring_link_0">
      <origin xyz="0 0 0.0082" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <!-- ring_0: ab/adduction (turns the finger about its base axis); A1 joint_8..11; effort 0.31 N m (A2 cap) -->
  <joint name="ring_0" type="revolute">
    <parent link="palm"/>
    <child link="ring_link_0"/>
    <origin xyz="0.045958 0.0435 -0.0111" rpy="-3.054326 -1.570796 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.31" velocity="7"/>
  </joint>
  <!-- ring link 1 (A1 link_1 of its finger); 0.065 kg (A1) -->
  <link name="ring_link_1">
    <inertial>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <mass value="0.065"/>
      <inertia ixx="1.989e-05" ixy="0" ixz="0" iyy="1.788e-05" iyz="0" izz="6.177e-06"/>
    </inertial>
    <!-- ring_link_1: 0.0196 x 0.0275 x 0.054 along z (A1) -->
    <visual name="ring_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="ring_link_1">
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <!-- ring_1: proximal flexion (MCP); A1 joint_8..11; effort 0.56 N m (A2 cap) -->
  <joint name="ring_1" type="revolute">
    <parent link="ring_link_0"/>
    <child link="ring_link_1"/>
    <origin xyz="0 0 0.0164" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.56" velocity="7"/>
  </joint>
  <!-- ring link 2 (A1 link_2 of its finger); 0.0355 kg (A1) -->
  <link name="ring_link_2">
    <inertial>
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <mass value="0.0355"/>
      <inertia ixx="6.599e-06" ixy="0" ixz="0" iyy="5.499e-06" iyz="0" izz="3.374e-06"/>
    </inertial>
    <!-- ring_link_2: 0.0196 x 0.0275 x 0.0384 along z (A1) -->
    <visual name="ring_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="ring_link_2">
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <!-- ring_2: middle flexion (PIP); A1 joint_8..11; effort 0.375 N m (A2 cap) -->
  <joint name="ring_2" type="revolute">
    <parent link="ring_link_1"/>
    <child link="ring_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.375" velocity="7"/>
  </joint>
  <!-- ring link 3 (A1 link_3 of its finger); 0.0096 kg (A1) -->
  <link name="ring_link_3">
    <inertial>
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <mass value="0.0096"/>
      <inertia ixx="1.175e-06" ixy="0" ixz="0" iyy="8.776e-07" iyz="0" izz="9.123e-07"/>
    </inertial>
    <!-- ring_link_3: 0.0196 x 0.0275 x 0.0267 along z (A1) -->
    <visual name="ring_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="ring_link_3">
      <origin xyz="0 0 0.01335" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <!-- ring_3: distal flexion (DIP); A1 joint_8..11; effort 0.24 N m (A2 cap) -->
  <joint name="ring_3" type="revolute">
    <parent link="ring_link_2"/>
    <child link="ring_link_3"/>
    <origin xyz="0 0 0.0384" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.24" velocity="7"/>
  </joint>
  <!-- ring fingertip, 0.0168 kg (A1) -->
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.677e-07" ixy="0" ixz="0" iyy="9.677e-07" iyz="0" izz="9.677e-07"/>
    </inertial>
    <!-- fingertip: sphere r 0.012 (A1) -->
    <visual name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <!-- tip sphere centre 0.0267 past the distal joint; the sphere ends 0.0387 past it (A1) -->
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_link_3"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0267" rpy="0 0 0"/>
  </joint>
  <!-- thumb base (A1 link_12), 0.0176 kg -->
  <link name="thumb_link_0">
    <inertial>
      <origin xyz="-0.0179 0.009 0.0145" rpy="0 0 0"/>
      <mass value="0.0176"/>
      <inertia ixx="4.732e-06" ixy="0" ixz="0" iyy="4.916e-06" iyz="0" izz="3.575e-06"/>
    </inertial>
    <!-- thumb_link_0: thumb base block (A1 link_12 box) -->
    <visual name="thumb_link_0">
      <origin xyz="-0.0179 0.009 0.0145" rpy="0 0 0"/>
      <geometry><box size="0.0358 0.034 0.0455"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="thumb_link_0">
      <origin xyz="-0.0179 0.009 0.0145" rpy="0 0 0"/>
      <geometry><box size="0.0358 0.034 0.0455"/></geometry>
    </collision>
  </link>
  <!-- thumb_0: thumb rotation towards opposition (A1 joint_12, axis -x; A1 origin (-0.0182 0.019333 -0.045987) rpy (0 -95deg -90deg) mapped to our palm frame); the margin is taken off both ends (A1); effort 0.44 N m (A2 cap) -->
  <joint name="thumb_0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_link_0"/>
    <origin xyz="0.001513 -0.019333 -0.0293" rpy="1.570796 0 -0.087266"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.263" upper="1.396" effort="0.44" velocity="7"/>
  </joint>
  <!-- thumb link 1 (A1 link_13), 0.0119 kg -->
  <link name="thumb_link_1">
    <inertial>
      <origin xyz="0 0 0.00885" rpy="0 0 0"/>
      <mass value="0.0119"/>
      <inertia ixx="1.061e-06" ixy="0" ixz="0" iyy="6.916e-07" iyz="0" izz="1.131e-06"/>
    </inertial>
    <!-- thumb_link_1: 0.0196 x 0.0275 x 0.0177 along z (A1) -->
    <visual name="thumb_link_1">
      <origin xyz="0 0 0.00885" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0177"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="thumb_link_1">
      <origin xyz="0 0 0.00885" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0177"/></geometry>
    </collision>
  </link>
  <!-- thumb_1: thumb swing (A1 joint_13); effort 0.34 N m (A2 cap) -->
  <joint name="thumb_1" type="revolute">
    <parent link="thumb_link_0"/>
    <child link="thumb_link_1"/>
    <origin xyz="-0.027 0.005 0.0399" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.105" upper="1.163" effort="0.34" velocity="7"/>
  </joint>
  <!-- thumb link 2 (A1 link_14), 0.038 kg -->
  <link name="thumb_link_2">
    <inertial>
      <origin xyz="0 0 0.0257" rpy="0 0 0"/>
      <mass value="0.038"/>
      <inertia ixx="1.076e-05" ixy="0" ixz="0" iyy="9.583e-06" iyz="0" izz="3.611e-06"/>
    </inertial>
    <!-- thumb_link_2: 0.0196 x 0.0275 x 0.0514 along z (A1) -->
    <visual name="thumb_link_2">
      <origin xyz="0 0 0.0257" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0514"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="thumb_link_2">
      <origin xyz="0 0 0.0257" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0514"/></geometry>
    </collision>
  </link>
  <!-- thumb_2: thumb proximal flexion (A1 joint_14); effort 0.225 N m (A2 cap) -->
  <joint name="thumb_2" type="revolute">
    <parent link="thumb_link_1"/>
    <child link="thumb_link_2"/>
    <origin xyz="0 0 0.0177" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.189" upper="1.644" effort="0.225" velocity="7"/>
  </joint>
  <!-- thumb link 3 (A1 link_15), 0.0388 kg -->
  <link name="thumb_link_3">
    <inertial>
      <origin xyz="0 0 0.02115" rpy="0 0 0"/>
      <mass value="0.0388"/>
      <inertia ixx="8.231e-06" ixy="0" ixz="0" iyy="7.027e-06" iyz="0" izz="3.687e-06"/>
    </inertial>
    <!-- thumb_link_3: 0.0196 x 0.0275 x 0.0423 along z (A1) -->
    <visual name="thumb_link_3">
      <origin xyz="0 0 0.02115" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0423"/></geometry>
      <material name="link"/>
    </visual>
    <collision name="thumb_link_3">
      <origin xyz="0 0 0.02115" rpy="0 0 0"/>
      <geometry><box size="0.0196 0.0275 0.0423"/></geometry>
    </collision>
  </link>
  <!-- thumb_3: thumb distal flexion (A1 joint_15); effort 0.225 N m (A2 cap) -->
  <joint name="thumb_3" type="revolute">
    <parent link="thumb_link_2"/>
    <child link="thumb_link_3"/>
    <origin xyz="0 0 0.0514" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.162" upper="1.719" effort="0.225" velocity="7"/>
  </joint>
  <!-- thumb fingertip, 0.0168 kg (A1) -->
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.677e-07" ixy="0" ixz="0" iyy="9.677e-07" iyz="0" izz="9.677e-07"/>
    </inertial>
    <!-- fingertip: sphere r 0.012 (A1) -->
    <visual name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <!-- tip sphere centre 0.0423 past the thumb's distal joint (A1: 0.0543 - 0.012) -->
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_link_3"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0423" rpy="0 0 0"/>
  </joint>
</robot>
