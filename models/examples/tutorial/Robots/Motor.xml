<?xml version="1.0" encoding="UTF-8"?>
<robot id="7301001" name="Motor">
  <cuboid id="1" name="bench" size="0.6 0.4 0.04"/>
  <render ref="1" color="lightgray"/>
  <cylinder id="2" name="stator" radius="0.06" height="0.12"/>
  <assembly id="3" name="housing" ref="2">
    <translate xyz="0 0 0.08"/>
  </assembly>
  <render ref="3" color="dimgray"/>
  <joint id="4" name="Shaft">
    <link>
      <pre>
        <translate xyz="0 0 0.14"/>
      </pre>
      <drive type="rotation" axis="0 0 1"/>
    </link>
    <cylinder id="5" name="disc" radius="0.15" height="0.02"/>
    <render ref="5" color="steelblue"/>
    <cuboid id="6" name="marker" size="0.13 0.03 0.02"/>
    <assembly id="7" name="pointer" ref="6">
      <translate xyz="0.075 0 0.02"/>
    </assembly>
    <render ref="7" color="orange"/>
    <probe id="8" name="tip" position="0.14 0 0.03"/>
  </joint>
</robot>
