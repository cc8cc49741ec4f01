<?xml version="1.0"?>
<!--
  parallel-jaw: a Franka-hand-like two-finger parallel gripper, our own simplified model.
  Written from the numbers in /work/shared/HANDS.md section 1 (source ids F1..F7); no URDF,
  xacro or mesh was copied. Boxes only.

  Frame of the root link `hand`: origin at the flange / mount face, z = approach (out of the
  flange towards the object), y = finger travel. On a Panda / FR3 the hand sits on link8 with
  rpy (0 0 -pi/4) [F3]; that mounting rotation is the arm's business, not this file's.
  TCP (grasp description): (0 0 0.1034) in `hand` = finger joint height 0.0584 + pad centre
  0.045 [F1, F2].

  Fingers: prismatic, 0..0.04 m each; finger_joint2 mimics finger_joint1, so the gap between
  the two pad faces is exactly 2 q (0 closed, 0.080 open) [F1: 0-0.04 per finger, 80 mm stroke].
  effort 70 = the 70 N continuous grasp force (second-hand datasheet figure [F7]; the maximum
  is 140 N [F7]; the Franka URDF's 100 is a placeholder [F1]). velocity 0.05 m/s per finger =
  datasheet 50 mm/s [F7, second-hand] (the Franka URDF says 0.2 [F1]).
  Masses: hand 0.73 kg, finger 0.015 kg [F4, not official values]; inertias are computed from
  our boxes (rough).
-->
<robot name="parallel-jaw">
  <material name="housing"><color rgba="0.85 0.85 0.85 1"/></material>
  <material name="finger"><color rgba="0.25 0.25 0.25 1"/></material>
  <!-- body: everything lies in z 0..0.0584 (the finger joint plane) -->
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.030999" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="2.523e-03" ixy="0" ixz="0" iyy="3.908e-04" iyz="0" izz="2.537e-03"/>
    </inertial>
    <!-- mount_plate: 0.063 x 0.110 flange plate, z 0..0.010 (F5 mount plate 0.063 x 0.110 x 0.0126) -->
    <visual name="mount_plate">
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.063 0.11 0.01"/></geometry>
      <material name="housing"/>
    </visual>
    <collision name="mount_plate">
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.063 0.11 0.01"/></geometry>
    </collision>
    <!-- housing: 0.057 x 0.204, z 0.010..0.0584 (F5 housing 0.057 x 0.204 x 0.080, cut at the finger joint plane z = 0.0584 so nothing of the body lies in front of the fingers' base) -->
    <visual name="housing">
      <origin xyz="0 0 0.0342" rpy="0 0 0"/>
      <geometry><box size="0.057 0.204 0.0484"/></geometry>
      <material name="housing"/>
    </visual>
    <collision name="housing">
      <origin xyz="0 0 0.0342" rpy="0 0 0"/>
      <geometry><box size="0.057 0.204 0.0484"/></geometry>
    </collision>
  </link>
  <!-- left finger, frame at the finger joint; pad face at y = 0, nothing at y < 0 -->
  <link name="left_finger">
    <inertial>
      <origin xyz="0 0.013747 0.023579" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.772e-06" ixy="0" ixz="0" iyy="3.643e-06" iyz="9.670e-07" izz="1.080e-06"/>
    </inertial>
    <!-- mount: screw mount block, y 0.011..0.026 (F1 screw-mount box, our z 0..0.020) -->
    <visual name="mount">
      <origin xyz="0 0.0185 0.01" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="mount">
      <origin xyz="0 0.0185 0.01" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <!-- sledge: web from the mount up to the pad, y 0.006..0.020, z 0.015..0.040 (stands in for F1's sledge + diagonal) -->
    <visual name="sledge">
      <origin xyz="0 0.013 0.0275" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.014 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="sledge">
      <origin xyz="0 0.013 0.0275" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.014 0.025"/></geometry>
    </collision>
    <!-- pad: rubber tip, y 0..0.010, z 0.03625..0.05375; contact face at y = 0 (F1, F5) -->
    <visual name="pad">
      <origin xyz="0 0.005 0.045" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.01 0.0175"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="pad">
      <origin xyz="0 0.005 0.045" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.01 0.0175"/></geometry>
    </collision>
  </link>
  <!-- right finger: the left finger mirrored in y; pad face at y = 0, nothing at y > 0 -->
  <link name="right_finger">
    <inertial>
      <origin xyz="0 -0.013747 0.023579" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3.772e-06" ixy="0" ixz="0" iyy="3.643e-06" iyz="-9.670e-07" izz="1.080e-06"/>
    </inertial>
    <!-- mount: screw mount block, y 0.011..0.026 (F1 screw-mount box, our z 0..0.020) -->
    <visual name="mount">
      <origin xyz="0 -0.0185 0.01" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="mount">
      <origin xyz="0 -0.0185 0.01" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <!-- sledge: web from the mount up to the pad, y 0.006..0.020, z 0.015..0.040 (stands in for F1's sledge + diagonal) -->
    <visual name="sledge">
      <origin xyz="0 -0.013 0.0275" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.014 0.025"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="sledge">
      <origin xyz="0 -0.013 0.0275" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.014 0.025"/></geometry>
    </collision>
    <!-- pad: rubber tip, y -0.010..0, z 0.03625..0.05375; contact face at y = 0 (F1, F5) -->
    <visual name="pad">
      <origin xyz="0 -0.005 0.045" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.01 0.0175"/></geometry>
      <material name="finger"/>
    </visual>
    <collision name="pad">
      <origin xyz="0 -0.005 0.045" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.01 0.0175"/></geometry>
    </collision>
  </link>
  <!-- left finger moves +y as q grows [F1]; 70 N continuous [F7] -->
  <joint name="finger_joint1" type="prismatic">
    <parent link="hand"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="0.05"/>
  </joint>
  <!-- right finger moves -y; follows finger_joint1 (one motor, rack coupling) [F1, F6] -->
  <joint name="finger_joint2" type="prismatic">
    <parent link="hand"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="0.05"/>
    <mimic joint="finger_joint1" multiplier="1" offset="0"/>
  </joint>
</robot>
