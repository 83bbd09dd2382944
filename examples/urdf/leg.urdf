<?xml version="1.0"?>
<!-- A hip-knee-ankle leg for docs/urdf.md: the numbers of models/exo3.toml (made up from the paper and Winter's table), as a URDF. -->
<robot name="leg">
  <link name="pelvis"/>
  <link name="thigh"><inertial><origin xyz="0.0 0.0 -0.25" rpy="0.0 0.0 0.0"/><mass value="3.0"/><inertia ixx="0.06" ixy="0.005000000000000001" ixz="0.0025000000000000005" iyy="0.05" iyz="0.001" izz="0.020000000000000004"/></inertial></link>
  <joint name="hip" type="revolute"><parent link="pelvis"/><child link="thigh"/><origin xyz="0.0 0.0 -0.0" rpy="0.0 -0.0 0.0"/><axis xyz="0.0 -1.0 0.0"/><limit effort="100" velocity="10" lower="-6" upper="6"/></joint>
  <link name="shank"><inertial><origin xyz="0.0 0.0 -0.2" rpy="0.0 0.0 0.0"/><mass value="2.0"/><inertia ixx="0.024" ixy="0.002" ixz="0.001" iyy="0.02" iyz="0.0004" izz="0.008"/></inertial></link>
  <joint name="knee" type="revolute"><parent link="thigh"/><child link="shank"/><origin xyz="0.0 0.0 -0.5" rpy="0.0 -0.0 0.0"/><axis xyz="0.0 1.0 0.0"/><limit effort="100" velocity="10" lower="-6" upper="6"/></joint>
  <link name="foot"><inertial><origin xyz="0.0 0.0 -0.125" rpy="0.0 0.0 0.0"/><mass value="0.62"/><inertia ixx="0.01044" ixy="0.00087" ixz="0.000435" iyy="0.0087" iyz="0.000174" izz="0.00348"/></inertial></link>
  <joint name="ankle" type="revolute"><parent link="shank"/><child link="foot"/><origin xyz="0.0 0.0 -0.4" rpy="0.0 -1.5707963267948966 0.0"/><axis xyz="0.0 -1.0 0.0"/><limit effort="100" velocity="10" lower="-6" upper="6"/></joint>
  <link name="toe"/>
  <joint name="toe_frame" type="fixed"><parent link="foot"/><child link="toe"/><origin xyz="0.0 0.0 -0.25" rpy="0.0 0.0 0.0"/></joint>
</robot>
