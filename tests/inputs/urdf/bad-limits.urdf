<?xml version="1.0"?>
<!-- 2-DoF planar arm (Fig. 5.1 of the thesis): two 1 m, 1 kg links in the x-y plane, gravity along -y would make
     it a vertical arm; here the plane is vertical (x-z) and the joints turn about y. -->
<robot name="planar2">
  <mujoco><compiler angle="radian" fusestatic="false" discardvisual="true" balanceinertia="false"/></mujoco>
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="3.14" upper="-3.14" effort="100" velocity="10"/>
  </joint>
  <link name="upper"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
    <inertia ixx="0.001" iyy="0.0833" izz="0.0833" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="10"/>
  </joint>
  <link name="lower"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
    <inertia ixx="0.001" iyy="0.0833" izz="0.0833" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tip_joint" type="fixed"><parent link="lower"/><child link="tip"/><origin xyz="1 0 0"/></joint>
  <link name="tip"/>
</robot>
