<?xml version="1.0"?>
<!-- A quadruped for bench_fixed_links: base and four 3-joint legs, no fixed links. -->
<robot name="quadruped_plain">
  <link name="base"><inertial><origin xyz="0.01 0.003 0.005"/><mass value="1.5"/><inertia ixx="0.02" ixy="0.002" ixz="-0.002" iyy="0.05" iyz="0.001" izz="0.06"/></inertial></link>
  <link name="leg0_hip"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg0_upper"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg0_lower"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_hip"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_upper"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_lower"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_hip"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_upper"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_lower"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_hip"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_upper"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_lower"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <joint name="leg0_hip_joint" type="revolute"><parent link="base"/><child link="leg0_hip"/><origin xyz="0.2 0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg0_upper_joint" type="revolute"><parent link="leg0_hip"/><child link="leg0_upper"/><origin xyz="0 0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg0_lower_joint" type="revolute"><parent link="leg0_upper"/><child link="leg0_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_hip_joint" type="revolute"><parent link="base"/><child link="leg1_hip"/><origin xyz="0.2 -0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_upper_joint" type="revolute"><parent link="leg1_hip"/><child link="leg1_upper"/><origin xyz="0 -0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_lower_joint" type="revolute"><parent link="leg1_upper"/><child link="leg1_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_hip_joint" type="revolute"><parent link="base"/><child link="leg2_hip"/><origin xyz="-0.2 0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_upper_joint" type="revolute"><parent link="leg2_hip"/><child link="leg2_upper"/><origin xyz="0 0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_lower_joint" type="revolute"><parent link="leg2_upper"/><child link="leg2_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_hip_joint" type="revolute"><parent link="base"/><child link="leg3_hip"/><origin xyz="-0.2 -0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_upper_joint" type="revolute"><parent link="leg3_hip"/><child link="leg3_upper"/><origin xyz="0 -0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_lower_joint" type="revolute"><parent link="leg3_upper"/><child link="leg3_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
</robot>
