<?xml version="1.0"?>
<!--
  three-finger: a BarrettHand-BH8-282-like three-finger hand, our own simplified model.
  Written from the numbers in /work/shared/HANDS.md section 4 (source ids B1..B6): the DH
  structure, lengths and ranges only; no URDF, xacro, graspit file or mesh was copied
  (B1, B2, B4 are GPL-3.0; we use facts, not their text). Boxes, one cylinder, spheres.

  Root link `palm`: origin at the centre of the palm's top face (the plane the three knuckle
  blocks sit on), z = approach (out of the palm towards the object); the palm body lies at
  z -0.070..0. F1 spread axis at (+0.025, 0), F2 at (-0.025, 0), F3's knuckle at (0, -0.050)
  (B1 base translations). Knuckle (proximal) axes at z = +0.0125, 0.0825 above the flange
  face at z = -0.070 (B6 Dw = 0.084, B4 0.0802).

  Spread: f1_spread 0..pi about palm -z, f2_spread about palm +z and mimics f1_spread with
  multiplier +1, so the two fingers swing symmetrically, mirror images about the palm's y-z
  plane (one motor, B5). spread 0: F1 and F2 side by side at y = +0.050 opposing F3 at
  y = -0.050; pi/2: F1 and F2 opposing each other along x; pi: all three side by side at
  y = -0.050. The spread effort (2.0 N m) and all velocities (2.0 rad/s, B3) are not
  documented forces: the effort is our guess.

  Knuckle zero is the real hand's zero: the finger lies flat, pointing radially out of the
  palm (B3's zero; B1 measures the proximal DH angle d1 + 5 deg from the radial direction).
  Raising the knuckle lifts the finger towards +z: at about 1.5 rad it points along +z in
  front of the palm, beyond that it curls over the palm axis; 2.44 is 50 deg past upright.
  The distal link carries a fixed 40 deg bend (B1) in the distal joint's origin.

  Each finger: spread (F1, F2) -> knuckle -> distal. The link frames have x along the link
  and +z on the palmar (inner) side; the fingertip sphere (r 0.010) is at (0.047 0 0) in
  fN_distal_link.
-->
<robot name="three-finger">
  <material name="palm"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="finger"><color rgba="0.3 0.3 0.35 1"/></material>
  <material name="tip"><color rgba="0.15 0.15 0.15 1"/></material>
  <!-- palm; flange (wrist) face at z = -0.070 -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="0.6335"/>
      <inertia ixx="5.794e-04" ixy="0" ixz="0" iyy="5.794e-04" iyz="0" izz="6.414e-04"/>
    </inertial>
    <!-- palm: cylinder r 0.045, z -0.070..0 (B2 palm r 0.045; B4 mass 0.6335 kg) -->
    <visual name="palm">
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
      <material name="palm"/>
    </visual>
    <collision name="palm">
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
    </collision>
  </link>
  <!-- f1 knuckle (spread) link; frame on the spread axis, x = radially out along the finger -->
  <link name="f1_base_link">
    <inertial>
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <mass value="0.1625"/>
      <inertia ixx="1.626e-05" ixy="0" ixz="0" iyy="6.052e-05" iyz="0" izz="5.985e-05"/>
    </inertial>
    <!-- knuckle block: from 0.012 behind the spread axis to the knuckle axis, 0.024 wide, z 0..0.025 (B2 link1 0.076 x 0.047 x 0.025; B4 mass 0.1625) -->
    <visual name="knuckle_block">
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="knuckle_block">
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.025"/></geometry>
    </collision>
  </link>
  <!-- f1 proximal link; frame at the knuckle axis, x along the link, +z = palmar (inner) side -->
  <link name="f1_proximal_link">
    <inertial>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <mass value="0.058"/>
      <inertia ixx="4.084e-06" ixy="0" ixz="0" iyy="2.543e-05" iyz="0" izz="2.602e-05"/>
    </inertial>
    <!-- proximal: 0.070 x 0.022 wide x 0.019 thick along x (B1 a = 0.070; B2 link2 0.027 x 0.019 section) -->
    <visual name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
    </collision>
  </link>
  <!-- f1 distal link; frame at the distal axis, x along the link, +z = palmar side -->
  <link name="f1_distal_link">
    <inertial>
      <origin xyz="0.025833 0 0" rpy="0 0 0"/>
      <mass value="0.0342"/>
      <inertia ixx="1.996e-06" ixy="0" ixz="0" iyy="8.900e-06" iyz="0" izz="8.987e-06"/>
    </inertial>
    <!-- distal: 0.040 x 0.020 x 0.019, x 0..0.040 (B2 link3 0.020 x 0.023 section) -->
    <visual name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
    </collision>
    <!-- fingertip: sphere r 0.010 centred at (0.047 0 0); tip end 0.057 from the distal axis (B2) -->
    <visual name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- f1 proximal flexion: 0 = finger flat, pointing radially out (Barrett zero, B1/B3); + lifts it towards +z and on over the palm axis. 0..2.44 (140 deg) [B3, B6]. effort 2.0 N m: 2.0 / 0.12 m lever (knuckle axis to tip) = 16.7 N at the tip, inside the 15 N [I] .. 20 N (2 kg load limit, B5) range -->
  <joint name="f1_knuckle" type="revolute">
    <parent link="f1_base_link"/>
    <child link="f1_proximal_link"/>
    <origin xyz="0.05 0 0.0125" rpy="0 -0.0429 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="2"/>
  </joint>
  <!-- f1 distal flexion, 0..0.84 (48 deg) [B3]. The origin carries the fixed 40 deg bend of the distal link (B1; B4 says 42). INDEPENDENT here; the real hand drives it from the knuckle motor, distal = knuckle / 3 until the TorqueSwitch breaks away (B1, B5). effort 1.0 N m = the fingertip torque sensor range (B5: about 20 N at 5 cm) -->
  <joint name="f1_distal" type="revolute">
    <parent link="f1_proximal_link"/>
    <child link="f1_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 -0.698132 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="1" velocity="2"/>
  </joint>
  <!-- F1 spread: 0..pi about palm -z, x of f1_base_link swings from palm +y towards +x (B1, B3) -->
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/>
    <child link="f1_base_link"/>
    <origin xyz="0.025 0 0" rpy="0 0 1.570796"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.141593" effort="2" velocity="2"/>
  </joint>
  <!-- f2 knuckle (spread) link; frame on the spread axis, x = radially out along the finger -->
  <link name="f2_base_link">
    <inertial>
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <mass value="0.1625"/>
      <inertia ixx="1.626e-05" ixy="0" ixz="0" iyy="6.052e-05" iyz="0" izz="5.985e-05"/>
    </inertial>
    <!-- knuckle block: from 0.012 behind the spread axis to the knuckle axis, 0.024 wide, z 0..0.025 (B2 link1 0.076 x 0.047 x 0.025; B4 mass 0.1625) -->
    <visual name="knuckle_block">
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="knuckle_block">
      <origin xyz="0.019 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.025"/></geometry>
    </collision>
  </link>
  <!-- f2 proximal link; frame at the knuckle axis, x along the link, +z = palmar (inner) side -->
  <link name="f2_proximal_link">
    <inertial>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <mass value="0.058"/>
      <inertia ixx="4.084e-06" ixy="0" ixz="0" iyy="2.543e-05" iyz="0" izz="2.602e-05"/>
    </inertial>
    <!-- proximal: 0.070 x 0.022 wide x 0.019 thick along x (B1 a = 0.070; B2 link2 0.027 x 0.019 section) -->
    <visual name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
    </collision>
  </link>
  <!-- f2 distal link; frame at the distal axis, x along the link, +z = palmar side -->
  <link name="f2_distal_link">
    <inertial>
      <origin xyz="0.025833 0 0" rpy="0 0 0"/>
      <mass value="0.0342"/>
      <inertia ixx="1.996e-06" ixy="0" ixz="0" iyy="8.900e-06" iyz="0" izz="8.987e-06"/>
    </inertial>
    <!-- distal: 0.040 x 0.020 x 0.019, x 0..0.040 (B2 link3 0.020 x 0.023 section) -->
    <visual name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
    </collision>
    <!-- fingertip: sphere r 0.010 centred at (0.047 0 0); tip end 0.057 from the distal axis (B2) -->
    <visual name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- f2 proximal flexion: 0 = finger flat, pointing radially out (Barrett zero, B1/B3); + lifts it towards +z and on over the palm axis. 0..2.44 (140 deg) [B3, B6]. effort 2.0 N m: 2.0 / 0.12 m lever (knuckle axis to tip) = 16.7 N at the tip, inside the 15 N [I] .. 20 N (2 kg load limit, B5) range -->
  <joint name="f2_knuckle" type="revolute">
    <parent link="f2_base_link"/>
    <child link="f2_proximal_link"/>
    <origin xyz="0.05 0 0.0125" rpy="0 -0.0429 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="2"/>
  </joint>
  <!-- f2 distal flexion, 0..0.84 (48 deg) [B3]. The origin carries the fixed 40 deg bend of the distal link (B1; B4 says 42). INDEPENDENT here; the real hand drives it from the knuckle motor, distal = knuckle / 3 until the TorqueSwitch breaks away (B1, B5). effort 1.0 N m = the fingertip torque sensor range (B5: about 20 N at 5 cm) -->
  <joint name="f2_distal" type="revolute">
    <parent link="f2_proximal_link"/>
    <child link="f2_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 -0.698132 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="1" velocity="2"/>
  </joint>
  <!-- F2 spread: about palm +z, follows f1_spread (multiplier 1): mirror image of F1, from +y towards -x (B5: one spread motor) -->
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/>
    <child link="f2_base_link"/>
    <origin xyz="-0.025 0 0" rpy="0 0 1.570796"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.141593" effort="2" velocity="2"/>
    <mimic joint="f1_spread" multiplier="1" offset="0"/>
  </joint>
  <!-- f3 fixed base; frame at the palm centre, x = radially out towards F3 (palm -y) -->
  <link name="f3_base_link">
    <inertial>
      <origin xyz="0.038 0 0.0125" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.004e-06" ixy="0" ixz="0" iyy="5.004e-06" iyz="0" izz="4.800e-06"/>
    </inertial>
    <!-- F3 post: radially 0.026..0.050 from the palm centre, 0.024 wide, z 0..0.025 (B2 F3 post y -0.064..-0.027; mass is our guess) -->
    <visual name="F3_post">
      <origin xyz="0.038 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.024 0.024 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="F3_post">
      <origin xyz="0.038 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.024 0.024 0.025"/></geometry>
    </collision>
  </link>
  <!-- F3 has no spread (B1, B3) -->
  <joint name="f3_base_joint" type="fixed">
    <parent link="palm"/>
    <child link="f3_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 -1.570796"/>
  </joint>
  <!-- f3 proximal link; frame at the knuckle axis, x along the link, +z = palmar (inner) side -->
  <link name="f3_proximal_link">
    <inertial>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <mass value="0.058"/>
      <inertia ixx="4.084e-06" ixy="0" ixz="0" iyy="2.543e-05" iyz="0" izz="2.602e-05"/>
    </inertial>
    <!-- proximal: 0.070 x 0.022 wide x 0.019 thick along x (B1 a = 0.070; B2 link2 0.027 x 0.019 section) -->
    <visual name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="proximal">
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.022 0.019"/></geometry>
    </collision>
  </link>
  <!-- f3 distal link; frame at the distal axis, x along the link, +z = palmar side -->
  <link name="f3_distal_link">
    <inertial>
      <origin xyz="0.025833 0 0" rpy="0 0 0"/>
      <mass value="0.0342"/>
      <inertia ixx="1.996e-06" ixy="0" ixz="0" iyy="8.900e-06" iyz="0" izz="8.987e-06"/>
    </inertial>
    <!-- distal: 0.040 x 0.020 x 0.019, x 0..0.040 (B2 link3 0.020 x 0.023 section) -->
    <visual name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="distal">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.019"/></geometry>
    </collision>
    <!-- fingertip: sphere r 0.010 centred at (0.047 0 0); tip end 0.057 from the distal axis (B2) -->
    <visual name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tip"/>
    </visual>
    <collision name="fingertip">
      <origin xyz="0.047 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- f3 proximal flexion: 0 = finger flat, pointing radially out (Barrett zero, B1/B3); + lifts it towards +z and on over the palm axis. 0..2.44 (140 deg) [B3, B6]. effort 2.0 N m: 2.0 / 0.12 m lever (knuckle axis to tip) = 16.7 N at the tip, inside the 15 N [I] .. 20 N (2 kg load limit, B5) range -->
  <joint name="f3_knuckle" type="revolute">
    <parent link="f3_base_link"/>
    <child link="f3_proximal_link"/>
    <origin xyz="0.05 0 0.0125" rpy="0 -0.0429 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.44" effort="2" velocity="2"/>
  </joint>
  <!-- f3 distal flexion, 0..0.84 (48 deg) [B3]. The origin carries the fixed 40 deg bend of the distal link (B1; B4 says 42). INDEPENDENT here; the real hand drives it from the knuckle motor, distal = knuckle / 3 until the TorqueSwitch breaks away (B1, B5). effort 1.0 N m = the fingertip torque sensor range (B5: about 20 N at 5 cm) -->
  <joint name="f3_distal" type="revolute">
    <parent link="f3_proximal_link"/>
    <child link="f3_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 -0.698132 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.84" effort="1" velocity="2"/>
  </joint>
</robot>
