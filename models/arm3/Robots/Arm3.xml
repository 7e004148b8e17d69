<?xml version="1.0" encoding="UTF-8"?>
<robot id="1797486350218" name="Arm3">
  <cylinder id="1" name="base_link" radius="0.1" height="0.1"/>
  <assembly id="2" ref="1">
    <translate xyz="0 0 0.05"/>
  </assembly>
  <render ref="2" color="0.25 0.25 0.28"/>
  <probe id="3" name="base_link"/>
  <joint id="4" name="waist" lower="-2.9" upper="2.9" effort="60" velocity="1.5">
    <link>
      <pre>
        <translate xyz="0 0 0.1"/>
      </pre>
      <drive type="rotation" axis="0 0 1"/>
    </link>
    <cylinder id="5" name="turret" radius="0.06" height="0.2"/>
    <assembly id="6" ref="5">
      <translate xyz="0 0 0.1"/>
    </assembly>
    <render ref="6" color="0.8 0.8 0.82"/>
    <probe id="7" name="turret"/>
    <joint id="8" name="shoulder" lower="-0.5" upper="1.8" effort="90" velocity="1.5">
      <link>
        <pre>
          <translate xyz="0 0 0.2"/>
        </pre>
        <drive type="rotation" axis="0 -1 0"/>
      </link>
      <cylinder id="9" name="upper_arm_hub" radius="0.045" height="0.1"/>
      <assembly id="10" ref="9">
        <rotate axis="1 0 0" angle="89.99999999999999"/>
      </assembly>
      <render ref="10" color="0.25 0.25 0.28"/>
      <cuboid id="11" name="upper_arm_beam" size="0.4 0.06 0.06"/>
      <assembly id="12" ref="11">
        <translate xyz="0.2 0 0"/>
      </assembly>
      <render ref="12" color="0.95 0.45 0.1"/>
      <probe id="13" name="upper_arm"/>
      <joint id="14" name="elbow" lower="-2.5" upper="0.2" effort="40" velocity="2">
        <link>
          <pre>
            <translate xyz="0.4 0 0"/>
          </pre>
          <drive type="rotation" axis="0 -1 0"/>
        </link>
        <cylinder id="15" name="forearm_hub" radius="0.04" height="0.09"/>
        <assembly id="16" ref="15">
          <rotate axis="1 0 0" angle="89.99999999999999"/>
        </assembly>
        <render ref="16" color="0.25 0.25 0.28"/>
        <cuboid id="17" name="forearm_beam" size="0.3 0.05 0.05"/>
        <assembly id="18" ref="17">
          <translate xyz="0.15 0 0"/>
        </assembly>
        <render ref="18" color="0.95 0.45 0.1"/>
        <probe id="19" name="forearm"/>
        <joint id="20" name="tool_mount">
          <link>
            <pre>
              <translate xyz="0.3 0 0"/>
            </pre>
          </link>
          <sphere id="21" name="tool" radius="0.03"/>
          <render ref="21" color="0.8 0.8 0.82"/>
          <probe id="22" name="tool"/>
        </joint>
      </joint>
    </joint>
  </joint>
</robot>
