<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="-1" upper="inf" effort="1" velocity="1"/>
  </joint>
</robot>
