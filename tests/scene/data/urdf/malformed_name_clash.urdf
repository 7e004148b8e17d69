<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="wrist"/>
  <joint name="wrist" type="continuous">
    <parent link="base"/>
    <child link="wrist"/>
  </joint>
</robot>
