<?xml version="1.0"?>
<!-- PUMA 560: Corke Robotics Toolbox standard DH + Armstrong inertial parameters. Generated; see README.md. -->
<robot name="puma560">
  <mujoco><compiler angle="radian" fusestatic="false" discardvisual="true" balanceinertia="false"/></mujoco>
  <link name="base_link"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link1"><inertial><origin xyz="0 0 0" rpy="1.570796327 0 0"/><mass value="0.001"/>
    <inertia ixx="0.18" iyy="0.35" izz="0.18" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link2"><inertial><origin xyz="0.068 0.006 0.2275" rpy="0 0 0"/><mass value="17.4"/>
    <inertia ixx="0.13" iyy="0.524" izz="0.539" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link3"><inertial><origin xyz="0 0.07 0.16415" rpy="-1.570796327 0 0"/><mass value="4.8"/>
    <inertia ixx="0.0735" iyy="0.086" izz="0.0125" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link4"><inertial><origin xyz="0 1.163414459e-18 0.4508" rpy="1.570796327 0 0"/><mass value="0.82"/>
    <inertia ixx="0.0018" iyy="0.0013" izz="0.0018" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0.4318" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link5"><inertial><origin xyz="0 0 0" rpy="-1.570796327 0 0"/><mass value="0.34"/>
    <inertia ixx="0.0003" iyy="0.0004" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="3"/>
  </joint>
  <link name="link6"><inertial><origin xyz="0 0 0.032" rpy="0 0 0"/><mass value="0.09"/>
    <inertia ixx="0.00015" iyy="0.00015" izz="4e-05" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="flange_joint" type="fixed"><parent link="link6"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="flange"/>
</robot>
