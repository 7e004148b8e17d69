<?xml version="1.0"?>
<!-- every mapping of the URDF import once: geometries, materials, joint kinds, limits, meshes -->
<robot name="mapping">
  <material name="steel">
    <color rgba="0.6 0.65 0.7 1"/>
  </material>
  <link name="base">
    <visual>
      <geometry>
        <box size="0.4 0.3 0.1"/>
      </geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <geometry>
        <box size="0.4 0.3 0.1"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="1.5"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>
  <link name="column">
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry>
        <cylinder radius="0.04" length="0.4"/>
      </geometry>
      <material name="orange">
        <color rgba="1 0.5 0 0.5"/>
      </material>
    </visual>
    <visual name="knob">
      <origin xyz="0 0 0.4" rpy="0.1 0.2 0.3"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </visual>
  </link>
  <joint name="lift" type="prismatic">
    <parent link="column"/>
    <child link="carriage"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" effort="100" velocity="0.2"/>
  </joint>
  <link name="carriage">
    <visual>
      <geometry>
        <mesh filename="meshes/wedge.stl" scale="0.1 0.1 0.1"/>
      </geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0 0.1 0"/>
      <geometry>
        <mesh filename="meshes/wedge.stl" scale="0.1 0.2 0.1"/>
      </geometry>
    </visual>
  </link>
  <joint name="spin" type="continuous">
    <parent link="carriage"/>
    <child link="wheel"/>
    <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel">
    <visual>
      <geometry>
        <mesh filename="package://test_description/meshes/fin.stl"/>
      </geometry>
    </visual>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base"/>
    <child link="sensor"/>
    <origin xyz="-0.15 0 0.05" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="sensor"/>
</robot>
