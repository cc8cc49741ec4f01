<?xml version="1.0"?>
<!-- A test fixture: a two-finger jaw whose links are STL meshes, one found through
     package://, one through a path relative to this file. Written for grasp's tests. -->
<robot name="mesh_jaw">
  <link name="body">
    <collision><geometry><mesh filename="../meshes/body.stl"/></geometry></collision>
  </link>
  <link name="left">
    <collision><geometry><mesh filename="package://mesh_jaw/meshes/finger.stl"/></geometry></collision>
  </link>
  <link name="right">
    <!-- The same mesh turned half a turn about z: its inner face at y = 0 too. -->
    <collision><origin rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://mesh_jaw/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="left_joint" type="prismatic">
    <parent link="body"/><child link="left"/><origin xyz="0 0 0.0584"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="0.05"/>
  </joint>
  <joint name="right_joint" type="prismatic">
    <parent link="body"/><child link="right"/><origin xyz="0 0 0.0584"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="70" velocity="0.05"/>
    <mimic joint="left_joint"/>
  </joint>
</robot>
