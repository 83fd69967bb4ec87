<?xml version="1.0"?>
<!-- A planar arm that can fold onto itself (self-collision tests). Revolute joints about z keep
     base, l1, l2, l3 in one plane (link boxes centred on z = 0 of their frames, 8 cm above the
     base); `wrist` has no geometry (j4 rolls l3 about its own axis), and `tool` is welded to l3
     through the geometry-less `flange` by two fixed joints. -->
<robot name="folding_arm">
  <link name="base">
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.1 0.1 0.05"/></geometry></collision>
  </link>
  <link name="l1">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <link name="l2">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <link name="wrist"/>
  <link name="l3">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool">
    <collision><origin xyz="0.02 0 0"/><geometry><box size="0.06 0.06 0.06"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.08"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" velocity="1" effort="10"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1" effort="10"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="wrist"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1" effort="10"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="wrist"/><child link="l3"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1" effort="10"/>
  </joint>
  <joint name="j5" type="fixed">
    <parent link="l3"/><child link="flange"/><origin xyz="0.3 0 0"/>
  </joint>
  <joint name="j6" type="fixed">
    <parent link="flange"/><child link="tool"/><origin xyz="0 0 0"/>
  </joint>
</robot>
