<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.1 0.1 0.05"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
    <visual><origin rpy="0 abc 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
