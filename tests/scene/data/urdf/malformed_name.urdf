<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="upper arm"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper arm"/>
  </joint>
</robot>
