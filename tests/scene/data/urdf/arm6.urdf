<?xml version="1.0"?>
<!-- a six-joint arm (plus a prismatic stage and two fixed frames) with non-trivial rpy origins,
     for the kinematics check of the URDF import; the numbers are arbitrary on purpose -->
<robot name="arm6">
  <material name="blue">
    <color rgba="0.2 0.3 0.8 1"/>
  </material>
  <material name="grey">
    <color rgba="0.6 0.6 0.6 1"/>
  </material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry>
        <cylinder radius="0.12" length="0.1"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <link name="link1">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry>
        <box size="0.1 0.1 0.1"/>
      </geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.05 0 0.1" rpy="1.5707963267948966 0.1 -0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <link name="link2">
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.4"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0.02 -0.01" rpy="-0.3 0.25 0.7"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <link name="link3">
    <visual>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="stage" type="prismatic">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.1 0 0.05" rpy="0.2 -1.1 0.4"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="100" velocity="0.5"/>
  </joint>
  <link name="link4">
    <visual>
      <origin xyz="0.05 0 0"/>
      <geometry>
        <box size="0.1 0.06 0.06"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="j4" type="continuous">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.3 0" rpy="-1.2 0.5 2.9"/>
    <axis xyz="0.3 -0.5 0.81"/>
  </joint>
  <link name="link5">
    <visual>
      <geometry>
        <cylinder radius="0.03" length="0.12"/>
      </geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="j5" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.08 -0.04 0.12" rpy="0.9 1.3 -0.6"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="link6">
    <visual>
      <geometry>
        <box size="0.05 0.05 0.08"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="j6" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.02 0.06" rpy="-2.2 -0.7 0.05"/>
    <axis xyz="1 1 0"/>
    <limit lower="-3" upper="3" effort="5" velocity="3"/>
  </joint>
  <link name="link7"/>
  <joint name="tool_mount" type="fixed">
    <parent link="link7"/>
    <child link="tool"/>
    <origin xyz="0 0 0.1" rpy="3.0 -0.4 1.0"/>
  </joint>
  <link name="tool"/>
  <joint name="camera_mount" type="fixed">
    <parent link="link2"/>
    <child link="camera"/>
    <origin xyz="0.1 0.1 0" rpy="0 0.5 0"/>
  </joint>
  <link name="camera"/>
</robot>
