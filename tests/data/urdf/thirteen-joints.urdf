<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="m0"/>
  <link name="m1"/>
  <link name="m2"/>
  <link name="m3"/>
  <link name="m4"/>
  <link name="m5"/>
  <link name="m6"/>
  <link name="m7"/>
  <link name="m8"/>
  <link name="m9"/>
  <link name="m10"/>
  <link name="m11"/>
  <link name="m12"/>
  <link name="tool"/>
  <joint name="j0" type="revolute"><parent link="base"/><child link="m0"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j1" type="revolute"><parent link="m0"/><child link="m1"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="m1"/><child link="m2"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="m2"/><child link="m3"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="m3"/><child link="m4"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j5" type="revolute"><parent link="m4"/><child link="m5"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j6" type="revolute"><parent link="m5"/><child link="m6"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j7" type="revolute"><parent link="m6"/><child link="m7"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j8" type="revolute"><parent link="m7"/><child link="m8"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j9" type="revolute"><parent link="m8"/><child link="m9"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j10" type="revolute"><parent link="m9"/><child link="m10"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j11" type="revolute"><parent link="m10"/><child link="m11"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j12" type="revolute"><parent link="m11"/><child link="m12"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="jt" type="fixed"><parent link="m12"/><child link="tool"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>

</robot>
