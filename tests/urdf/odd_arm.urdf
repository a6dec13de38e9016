<?xml version="1.0"?>
<!-- A test robot with what a D-H table cannot say directly: joint axes that
     are no axis of the frame, origins with all of xyz and rpy, inertials
     with their own origin, rotation and a full tensor, a prismatic joint on
     a slanted axis, a chain of fixed joints and a massless link. -->
<robot name="odd_arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.05 0.02 0.15" rpy="0.3 -0.2 0.5"/>
      <mass value="1.2"/>
      <inertia ixx="0.012" ixy="0.001" ixz="-0.0005" iyy="0.010" iyz="0.0007" izz="0.006"/>
    </inertial>
  </link>
  <link name="bracket"/>
  <link name="slider">
    <inertial>
      <origin xyz="0 0.01 -0.02" rpy="0 0 0.7"/>
      <mass value="0.4"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0008" ixy="0.0001" ixz="0.0002" iyy="0.004" iyz="-0.0001" izz="0.0041"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="-0.4 0.25 1.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0.1 -0.05 0.3" rpy="0.1 0.2 -0.3"/>
    <axis xyz="0.6 0.8 0"/>
  </joint>
  <joint name="bracket_mount" type="fixed">
    <parent link="upper"/>
    <child link="bracket"/>
    <origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="bracket"/>
    <child link="slider"/>
    <origin xyz="0.02 0 0.01" rpy="0 0.4 0"/>
    <axis xyz="1 1 1"/>
    <limit lower="-0.1" upper="0.2" effort="50" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="slider"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.2 0 0" rpy="0 0 0.2"/>
    <axis xyz="0 -0.3 0.9"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
</robot>
