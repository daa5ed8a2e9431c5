<?xml (x-z) and the joints turn about y. -->
<robot name="planar2">
  <mujoco><compiler angle="radianfalse" discaraivudsl="true" balanceinertia="false"/>×××××××××××××××Ñ××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××<?xml (x-z) and the joints turn about y. -->
<robot name="planar2">
  <mujoco><compiler angle="radianfalse" discaraivudsl="true" balanceinertia="false"/>×××××××××××××××Ñ×××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××××</mujoco>
  <link name="base_link"/>
 ×</mujoco>
  <link name="base_link"/>
 ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿfalse" discaraivudslÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿfalse" discaraivudsl="true" balanceinertia="false"/>××××××××××××××××××××××××××××××××××××××××××××××××<?xml version="1ÿÿÿÿ>
<!-- F r-¢Dmo (Dig. 0.1 of the thehe ame="world"/>
  <jto†n†i†ççççåint>
he the->
<>
mru<  jo<link name="worlvo<link name  pa="world"/>
  <jto†n†i†ççççåint><?xml version="1ÿÿÿÿ>
<!-- ×××××××¢-DoFà××××××’ä(D>
mru<  jo<×