<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="elbow" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 0"/>
  </joint>
</robot>
