<mujoco model="planar2">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="base_link" pos="0 0 0">
      <body name="upper" pos="0 0 0">
        <inertial pos="0.5 0 0" quat="0.5 0.5 0.5 0.5" mass="1" diaginertia="0.0833 0.0833 0.001"/>
        <joint name="shoulder" pos="0 0 0" axis="0 1 0" range="-3.14 3.14"/>
        <body name="lower" pos="1 0 0">
          <inertial pos="0.5 0 0" quat="0.5 0.5 0.5 0.5" mass="1" diaginertia="0.0833 0.0833 0.001"/>
          <joint name="elbow" pos="0 0 0" axis="0 1 0" range="-3.14 3.14"/>
          <body name="tip" pos="1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
