<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="hinge1" type="hinge">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
