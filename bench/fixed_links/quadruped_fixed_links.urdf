<?xml version="1.0"?>
<!-- A quadruped for bench_fixed_links: base and four 3-joint legs, with 45 links on fixed joints (covers, sensors, feet) hanging below the moving ones. -->
<robot name="quadruped_fixed_links">
  <link name="base"><inertial><origin xyz="0.01 0.003 0.005"/><mass value="1.5"/><inertia ixx="0.02" ixy="0.002" ixz="-0.002" iyy="0.05" iyz="0.001" izz="0.06"/></inertial></link>
  <link name="base_part0"><inertial><origin xyz="0.0 0.02 -0.01" rpy="0.0 0.2 0"/><mass value="0.05"/><inertia ixx="0.0001" ixy="9e-06" ixz="-9e-06" iyy="0.00012" iyz="4.5e-06" izz="9e-05"/></inertial></link>
  <link name="base_part1"><inertial><origin xyz="0.01 0.02 -0.01" rpy="0.1 0.2 0"/><mass value="0.060000000000000005"/><inertia ixx="0.0001" ixy="9e-06" ixz="-9e-06" iyy="0.00012" iyz="4.5e-06" izz="9e-05"/></inertial></link>
  <link name="base_part2"><inertial><origin xyz="0.02 0.02 -0.01" rpy="0.2 0.2 0"/><mass value="0.07"/><inertia ixx="0.0001" ixy="9e-06" ixz="-9e-06" iyy="0.00012" iyz="4.5e-06" izz="9e-05"/></inertial></link>
  <link name="base_part3"><inertial><origin xyz="0.03 0.02 -0.01" rpy="0.30000000000000004 0.2 0"/><mass value="0.08"/><inertia ixx="0.0001" ixy="9e-06" ixz="-9e-06" iyy="0.00012" iyz="4.5e-06" izz="9e-05"/></inertial></link>
  <link name="base_part4"><inertial><origin xyz="0.04 0.02 -0.01" rpy="0.4 0.2 0"/><mass value="0.09"/><inertia ixx="0.0001" ixy="9e-06" ixz="-9e-06" iyy="0.00012" iyz="4.5e-06" izz="9e-05"/></inertial></link>
  <link name="leg0_hip"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg0_hip_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_hip_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_hip_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_upper"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg0_upper_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_upper_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_upper_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_lower"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg0_lower_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_lower_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_lower_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg0_lower_part3"><inertial><origin xyz="0.009000000000000001 -0.002 -0.03" rpy="0 0.30000000000000004 0.3"/><mass value="0.035"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_hip"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_hip_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_hip_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_hip_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_upper"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_upper_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_upper_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_upper_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_lower"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg1_lower_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_lower_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_lower_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg1_lower_part3"><inertial><origin xyz="0.009000000000000001 -0.002 -0.03" rpy="0 0.30000000000000004 0.3"/><mass value="0.035"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_hip"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_hip_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_hip_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_hip_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_upper"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_upper_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_upper_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_upper_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_lower"><inertial><origin xyz="0.004 0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg2_lower_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_lower_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_lower_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg2_lower_part3"><inertial><origin xyz="0.009000000000000001 -0.002 -0.03" rpy="0 0.30000000000000004 0.3"/><mass value="0.035"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_hip"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.3"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_hip_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_hip_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_hip_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_upper"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.21999999999999997"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_upper_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_upper_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_upper_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_lower"><inertial><origin xyz="0.004 -0.01 -0.07"/><mass value="0.13999999999999999"/><inertia ixx="0.0011" ixy="3e-05" ixz="-3e-05" iyy="0.0013" iyz="1.5e-05" izz="0.0003"/></inertial></link>
  <link name="leg3_lower_part0"><inertial><origin xyz="0.0 -0.002 -0.0" rpy="0 0.0 0.3"/><mass value="0.02"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_lower_part1"><inertial><origin xyz="0.003 -0.002 -0.01" rpy="0 0.1 0.3"/><mass value="0.025"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_lower_part2"><inertial><origin xyz="0.006 -0.002 -0.02" rpy="0 0.2 0.3"/><mass value="0.03"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <link name="leg3_lower_part3"><inertial><origin xyz="0.009000000000000001 -0.002 -0.03" rpy="0 0.30000000000000004 0.3"/><mass value="0.035"/><inertia ixx="2e-05" ixy="1.5e-06" ixz="-1.5e-06" iyy="2.5e-05" iyz="7.5e-07" izz="1.5e-05"/></inertial></link>
  <joint name="base_part0_mount" type="fixed"><parent link="base"/><child link="base_part0"/><origin xyz="-0.1 0.03 0.04" rpy="0.1 0 0.0"/></joint>
  <joint name="base_part1_mount" type="fixed"><parent link="base"/><child link="base_part1"/><origin xyz="-0.05 0.03 0.04" rpy="0.1 0 0.2"/></joint>
  <joint name="base_part2_mount" type="fixed"><parent link="base"/><child link="base_part2"/><origin xyz="0.0 0.03 0.04" rpy="0.1 0 0.4"/></joint>
  <joint name="base_part3_mount" type="fixed"><parent link="base"/><child link="base_part3"/><origin xyz="0.05000000000000002 0.03 0.04" rpy="0.1 0 0.6000000000000001"/></joint>
  <joint name="base_part4_mount" type="fixed"><parent link="base"/><child link="base_part4"/><origin xyz="0.1 0.03 0.04" rpy="0.1 0 0.8"/></joint>
  <joint name="leg0_hip_joint" type="revolute"><parent link="base"/><child link="leg0_hip"/><origin xyz="0.2 0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg0_hip_part0_mount" type="fixed"><parent link="leg0_hip"/><child link="leg0_hip_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg0_hip_part1_mount" type="fixed"><parent link="leg0_hip_part0"/><child link="leg0_hip_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg0_hip_part2_mount" type="fixed"><parent link="leg0_hip_part1"/><child link="leg0_hip_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg0_upper_joint" type="revolute"><parent link="leg0_hip"/><child link="leg0_upper"/><origin xyz="0 0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg0_upper_part0_mount" type="fixed"><parent link="leg0_upper"/><child link="leg0_upper_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg0_upper_part1_mount" type="fixed"><parent link="leg0_upper_part0"/><child link="leg0_upper_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg0_upper_part2_mount" type="fixed"><parent link="leg0_upper_part1"/><child link="leg0_upper_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg0_lower_joint" type="revolute"><parent link="leg0_upper"/><child link="leg0_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg0_lower_part0_mount" type="fixed"><parent link="leg0_lower"/><child link="leg0_lower_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg0_lower_part1_mount" type="fixed"><parent link="leg0_lower_part0"/><child link="leg0_lower_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg0_lower_part2_mount" type="fixed"><parent link="leg0_lower_part1"/><child link="leg0_lower_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg0_lower_part3_mount" type="fixed"><parent link="leg0_lower_part2"/><child link="leg0_lower_part3"/><origin xyz="0 0.015 -0.06" rpy="0.15000000000000002 0 0.1"/></joint>
  <joint name="leg1_hip_joint" type="revolute"><parent link="base"/><child link="leg1_hip"/><origin xyz="0.2 -0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_hip_part0_mount" type="fixed"><parent link="leg1_hip"/><child link="leg1_hip_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg1_hip_part1_mount" type="fixed"><parent link="leg1_hip_part0"/><child link="leg1_hip_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg1_hip_part2_mount" type="fixed"><parent link="leg1_hip_part1"/><child link="leg1_hip_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg1_upper_joint" type="revolute"><parent link="leg1_hip"/><child link="leg1_upper"/><origin xyz="0 -0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_upper_part0_mount" type="fixed"><parent link="leg1_upper"/><child link="leg1_upper_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg1_upper_part1_mount" type="fixed"><parent link="leg1_upper_part0"/><child link="leg1_upper_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg1_upper_part2_mount" type="fixed"><parent link="leg1_upper_part1"/><child link="leg1_upper_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg1_lower_joint" type="revolute"><parent link="leg1_upper"/><child link="leg1_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg1_lower_part0_mount" type="fixed"><parent link="leg1_lower"/><child link="leg1_lower_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg1_lower_part1_mount" type="fixed"><parent link="leg1_lower_part0"/><child link="leg1_lower_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg1_lower_part2_mount" type="fixed"><parent link="leg1_lower_part1"/><child link="leg1_lower_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg1_lower_part3_mount" type="fixed"><parent link="leg1_lower_part2"/><child link="leg1_lower_part3"/><origin xyz="0 0.015 -0.06" rpy="0.15000000000000002 0 0.1"/></joint>
  <joint name="leg2_hip_joint" type="revolute"><parent link="base"/><child link="leg2_hip"/><origin xyz="-0.2 0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_hip_part0_mount" type="fixed"><parent link="leg2_hip"/><child link="leg2_hip_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg2_hip_part1_mount" type="fixed"><parent link="leg2_hip_part0"/><child link="leg2_hip_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg2_hip_part2_mount" type="fixed"><parent link="leg2_hip_part1"/><child link="leg2_hip_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg2_upper_joint" type="revolute"><parent link="leg2_hip"/><child link="leg2_upper"/><origin xyz="0 0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_upper_part0_mount" type="fixed"><parent link="leg2_upper"/><child link="leg2_upper_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg2_upper_part1_mount" type="fixed"><parent link="leg2_upper_part0"/><child link="leg2_upper_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg2_upper_part2_mount" type="fixed"><parent link="leg2_upper_part1"/><child link="leg2_upper_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg2_lower_joint" type="revolute"><parent link="leg2_upper"/><child link="leg2_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg2_lower_part0_mount" type="fixed"><parent link="leg2_lower"/><child link="leg2_lower_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg2_lower_part1_mount" type="fixed"><parent link="leg2_lower_part0"/><child link="leg2_lower_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg2_lower_part2_mount" type="fixed"><parent link="leg2_lower_part1"/><child link="leg2_lower_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg2_lower_part3_mount" type="fixed"><parent link="leg2_lower_part2"/><child link="leg2_lower_part3"/><origin xyz="0 0.015 -0.06" rpy="0.15000000000000002 0 0.1"/></joint>
  <joint name="leg3_hip_joint" type="revolute"><parent link="base"/><child link="leg3_hip"/><origin xyz="-0.2 -0.1 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_hip_part0_mount" type="fixed"><parent link="leg3_hip"/><child link="leg3_hip_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg3_hip_part1_mount" type="fixed"><parent link="leg3_hip_part0"/><child link="leg3_hip_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg3_hip_part2_mount" type="fixed"><parent link="leg3_hip_part1"/><child link="leg3_hip_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg3_upper_joint" type="revolute"><parent link="leg3_hip"/><child link="leg3_upper"/><origin xyz="0 -0.02 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_upper_part0_mount" type="fixed"><parent link="leg3_upper"/><child link="leg3_upper_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg3_upper_part1_mount" type="fixed"><parent link="leg3_upper_part0"/><child link="leg3_upper_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg3_upper_part2_mount" type="fixed"><parent link="leg3_upper_part1"/><child link="leg3_upper_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg3_lower_joint" type="revolute"><parent link="leg3_upper"/><child link="leg3_lower"/><origin xyz="0 0 -0.16"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="5" velocity="10"/></joint>
  <joint name="leg3_lower_part0_mount" type="fixed"><parent link="leg3_lower"/><child link="leg3_lower_part0"/><origin xyz="0 0.0 -0.0" rpy="0.0 0 0.1"/></joint>
  <joint name="leg3_lower_part1_mount" type="fixed"><parent link="leg3_lower_part0"/><child link="leg3_lower_part1"/><origin xyz="0 0.005 -0.02" rpy="0.05 0 0.1"/></joint>
  <joint name="leg3_lower_part2_mount" type="fixed"><parent link="leg3_lower_part1"/><child link="leg3_lower_part2"/><origin xyz="0 0.01 -0.04" rpy="0.1 0 0.1"/></joint>
  <joint name="leg3_lower_part3_mount" type="fixed"><parent link="leg3_lower_part2"/><child link="leg3_lower_part3"/><origin xyz="0 0.015 -0.06" rpy="0.15000000000000002 0 0.1"/></joint>
</robot>
