<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="shoulder" type="continuous">
    <parent link="torso"/>
    <child link="arm"/>
  </joint>
</robot>
