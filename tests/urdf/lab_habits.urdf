<?xml version="1.0"?>
<!-- What robot files from labs hold, in one small robot: a joint origin with a
     pitch 3.8 mrad from 90 degrees, links on fixed joints (one with a placeholder
     inertia, 1e-6 in every entry) below a moving link and above another moving
     joint, a <mimic> inside a fixed joint (it couples nothing), a real mimic
     joint (multiplier -1, offset 0.01) on a sibling of the joint it mimics, and a
     link of mass 0 with a non-zero inertia tensor. -->
<robot name="lab_habits">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.02 -0.01 0.15" rpy="0.2 0.1 -0.3"/>
      <mass value="2.5"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.028" iyz="0.0015" izz="0.01"/>
    </inertial>
  </link>
  <link name="sensor">
    <inertial>
      <origin xyz="0.01 0.02 0" rpy="0.5 0 0.25"/>
      <mass value="0.2"/>
      <inertia ixx="0.0004" ixy="0.00002" ixz="0" iyy="0.0003" iyz="0.00001" izz="0.0002"/>
    </inertial>
  </link>
  <link name="camera">
    <inertial>
      <origin xyz="0 0 0.01"/>
      <mass value="0.1"/>
      <inertia ixx="1e-6" ixy="1e-6" ixz="1e-6" iyy="1e-6" iyz="1e-6" izz="1e-6"/>
    </inertial>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <link name="finger_a">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <link name="finger_b">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <link name="foot">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0.05 0 0.3" rpy="0.1 1.567 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="upper"/>
    <child link="sensor"/>
    <origin xyz="0.1 0.02 -0.03" rpy="0.3 -0.2 0.5"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="sensor"/>
    <child link="camera"/>
    <origin xyz="0 0.03 0.02" rpy="0 0.7 0"/>
    <mimic joint="shoulder"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="camera"/>
    <child link="lower"/>
    <origin xyz="0.2 0 0" rpy="-0.4 1.5707 0.3"/>
    <axis xyz="0 1 1"/>
  </joint>
  <joint name="finger_a_joint" type="prismatic">
    <parent link="lower"/>
    <child link="finger_a"/>
    <origin xyz="0.25 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.2"/>
  </joint>
  <joint name="finger_b_joint" type="prismatic">
    <parent link="lower"/>
    <child link="finger_b"/>
    <origin xyz="0.25 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" effort="10" velocity="0.2"/>
    <mimic joint="finger_a_joint" multiplier="-1" offset="0.01"/>
  </joint>
  <joint name="ankle" type="revolute">
    <parent link="lower"/>
    <child link="foot"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="3"/>
  </joint>
</robot>
