<?xml version="1.0"?>
<!-- The physical tripod prototype: a round platform and three 3-DOF insect
     legs (hip yaw, hip pitch, knee), 120 degrees apart. tripodyn's tripod15
     model with the prototype's numbers:
       platform radius 0.12 m (hip-yaw axes), mass 3 kg, thickness 0.02 m
       hip link 0.04 m 0.1 kg, thigh 0.2 m 0.5 kg, shank 0.2 m 0.5 kg,
       links of square section 0.02 m x 0.02 m.
     Each link frame sits at its joint with x along the link; inertias are
     those of a thin disc and of slender bars, about the centre of mass.
     Import it with a floating base (README, "URDF in and out"). -->
<robot name="prototype">
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <!-- disc: m (3 r^2 + t^2) / 12 in the plane, m r^2 / 2 about the normal -->
      <inertia ixx="0.0109" ixy="0" ixz="0" iyy="0.0109" iyz="0" izz="0.0216"/>
    </inertial>
  </link>

  <!-- leg A -->
  <link name="A_hip">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.666666666666667e-06" ixy="0" ixz="0" iyy="1.6666666666666667e-05" iyz="0" izz="1.6666666666666667e-05"/>
    </inertial>
  </link>
  <link name="A_thigh">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="A_shank">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="A_foot"/>
  <joint name="A_hip_yaw" type="revolute">
    <parent link="platform"/>
    <child link="A_hip"/>
    <origin xyz="-0.06 0.10392304845413264 0" rpy="0 0 2.0943951023931953"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="A_hip_pitch" type="revolute">
    <parent link="A_hip"/>
    <child link="A_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="A_knee" type="revolute">
    <parent link="A_thigh"/>
    <child link="A_shank"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="5" velocity="6"/>
  </joint>
  <joint name="A_foot_fixed" type="fixed">
    <parent link="A_shank"/>
    <child link="A_foot"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>

  <!-- leg B -->
  <link name="B_hip">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.666666666666667e-06" ixy="0" ixz="0" iyy="1.6666666666666667e-05" iyz="0" izz="1.6666666666666667e-05"/>
    </inertial>
  </link>
  <link name="B_thigh">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="B_shank">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="B_foot"/>
  <joint name="B_hip_yaw" type="revolute">
    <parent link="platform"/>
    <child link="B_hip"/>
    <origin xyz="-0.06 -0.10392304845413264 0" rpy="0 0 -2.0943951023931953"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="B_hip_pitch" type="revolute">
    <parent link="B_hip"/>
    <child link="B_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="B_knee" type="revolute">
    <parent link="B_thigh"/>
    <child link="B_shank"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="5" velocity="6"/>
  </joint>
  <joint name="B_foot_fixed" type="fixed">
    <parent link="B_shank"/>
    <child link="B_foot"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>

  <!-- leg C -->
  <link name="C_hip">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.666666666666667e-06" ixy="0" ixz="0" iyy="1.6666666666666667e-05" iyz="0" izz="1.6666666666666667e-05"/>
    </inertial>
  </link>
  <link name="C_thigh">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="C_shank">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.3333333333333335e-05" ixy="0" ixz="0" iyy="0.0016833333333333333" iyz="0" izz="0.0016833333333333333"/>
    </inertial>
  </link>
  <link name="C_foot"/>
  <joint name="C_hip_yaw" type="revolute">
    <parent link="platform"/>
    <child link="C_hip"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="C_hip_pitch" type="revolute">
    <parent link="C_hip"/>
    <child link="C_thigh"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="6"/>
  </joint>
  <joint name="C_knee" type="revolute">
    <parent link="C_thigh"/>
    <child link="C_shank"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="5" velocity="6"/>
  </joint>
  <joint name="C_foot_fixed" type="fixed">
    <parent link="C_shank"/>
    <child link="C_foot"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
