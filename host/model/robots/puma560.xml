<mujoco model="puma560">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="base_link" pos="0 0 0">
      <body name="link1" pos="0 0 0">
        <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.001" diaginertia="0.35 0.18 0.18"/>
        <joint name="joint1" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
        <body name="link2" pos="0 0 0" quat="0.707107 0.707107 0 0">
          <inertial pos="0.068 0.006 0.2275" quat="0 0.707107 0 0.707107" mass="17.4" diaginertia="0.539 0.524 0.13"/>
          <joint name="joint2" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
          <body name="link3" pos="0.4318 0 0">
            <inertial pos="0 0.07 0.16415" quat="0.5 -0.5 0.5 0.5" mass="4.8" diaginertia="0.086 0.0735 0.0125"/>
            <joint name="joint3" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
            <body name="link4" pos="0.0203 0 0.15005" quat="0.707107 -0.707107 0 0">
              <inertial pos="0 0 0.4508" quat="-1.02552e-10 1 0 0" mass="0.82" diaginertia="0.0018 0.0018 0.0013"/>
              <joint name="joint4" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
              <body name="link5" pos="0 0 0.4318" quat="0.707107 0.707107 0 0">
                <inertial pos="0 0 0" quat="0.5 -0.5 0.5 0.5" mass="0.34" diaginertia="0.0004 0.0003 0.0003"/>
                <joint name="joint5" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
                <body name="link6" pos="0 0 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0 0 0.032" mass="0.09" diaginertia="0.00015 0.00015 4e-05"/>
                  <joint name="joint6" pos="0 0 0" axis="0 0 1" range="-2.8 2.8"/>
                  <body name="flange" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
