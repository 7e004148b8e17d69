<?xml version="1.0"?>
<!-- Arm3: a three-revolute-joint articulated arm (waist yaw, shoulder and elbow pitch) for BondSim's
     second mechanism. Lengths in m; the link lengths and masses match the parameters of arm3.bgm.
     The shoulder and elbow turn about -y, so that positive angles raise the arm. -->
<robot name="arm3">
  <material name="graphite">
    <color rgba="0.25 0.25 0.28 1"/>
  </material>
  <material name="signal_orange">
    <color rgba="0.95 0.45 0.1 1"/>
  </material>
  <material name="light_grey">
    <color rgba="0.8 0.8 0.82 1"/>
  </material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry>
        <cylinder radius="0.1" length="0.1"/>
      </geometry>
      <material name="graphite"/>
    </visual>
  </link>
  <joint name="waist" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.5"/>
  </joint>
  <link name="turret">
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry>
        <cylinder radius="0.06" length="0.2"/>
      </geometry>
      <material name="light_grey"/>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="1.8" effort="90" velocity="1.5"/>
  </joint>
  <link name="upper_arm">
    <visual name="hub">
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.045" length="0.1"/>
      </geometry>
      <material name="graphite"/>
    </visual>
    <visual name="beam">
      <origin xyz="0.2 0 0"/>
      <geometry>
        <box size="0.4 0.06 0.06"/>
      </geometry>
      <material name="signal_orange"/>
    </visual>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="0.2" effort="40" velocity="2"/>
  </joint>
  <link name="forearm">
    <visual name="hub">
      <origin rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.09"/>
      </geometry>
      <material name="graphite"/>
    </visual>
    <visual name="beam">
      <origin xyz="0.15 0 0"/>
      <geometry>
        <box size="0.3 0.05 0.05"/>
      </geometry>
      <material name="signal_orange"/>
    </visual>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0"/>
  </joint>
  <link name="tool">
    <visual>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
      <material name="light_grey"/>
    </visual>
  </link>
</robot>
