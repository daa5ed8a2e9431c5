<mujoco model="humanoid23">
  <compiler angle="radian" autolimits="true"/>
  <size njmax="500" nconmax="100"/>
  <default/>
  <worldbody>
    <body name="pelvis" pos="0 0 0">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="4" diaginertia="0.0181333 0.0166667 0.00813333"/>
      <body name="torso_1" pos="0 0 0.06">
        <inertial pos="0 0 0.02" quat="0.5 0.5 -0.5 0.5" mass="0.4" diaginertia="0.00018 0.000143333 0.000143333"/>
        <joint name="torso_pitch" pos="0 0 0" axis="0 1 0" range="-0.5 1.2"/>
        <body name="torso_2" pos="0 0 0.04">
          <inertial pos="0 0 0.02" quat="0.5 0.5 -0.5 0.5" mass="0.4" diaginertia="0.00018 0.000143333 0.000143333"/>
          <joint name="torso_roll" pos="0 0 0" axis="1 0 0" range="-0.6 0.6"/>
          <body name="chest" pos="0 0 0.04">
            <inertial pos="0 0 0.12" mass="7" diaginertia="0.0672 0.042 0.042"/>
            <joint name="torso_yaw" pos="0 0 0" axis="0 0 1" range="-1 1"/>
            <body name="neck_base" pos="0 0 0.26"/>
            <body name="l_shoulder_1" pos="0 0.15 0.22">
              <inertial pos="0 0.02 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
              <joint name="l_shoulder_pitch" pos="0 0 0" axis="0 1 0" range="-3 1.5"/>
              <body name="l_shoulder_2" pos="0 0.04 0">
                <inertial pos="0 0 -0.02" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
                <joint name="l_shoulder_roll" pos="0 0 0" axis="1 0 0" range="-0.3 2.5"/>
                <body name="l_upper_arm" pos="0 0 -0.04">
                  <inertial pos="0 0 -0.035" mass="0.6" diaginertia="0.00042875 0.00042875 0.0003675"/>
                  <joint name="l_shoulder_yaw" pos="0 0 0" axis="0 0 1" range="-1.5 1.5"/>
                  <body name="l_upper_arm_ft" pos="0 0 -0.07">
                    <inertial pos="0 0 -0.05" mass="0.9" diaginertia="0.00102563 0.00102563 0.00055125"/>
                    <body name="l_forearm" pos="0 0 -0.11">
                      <inertial pos="0 0 -0.085" mass="1" diaginertia="0.00263333 0.00263333 0.00045"/>
                      <joint name="l_elbow" pos="0 0 0" axis="0 1 0" range="-2.3 0"/>
                      <body name="l_forearm_skin" pos="0.03 0 -0.1"/>
                      <body name="l_hand" pos="0 0 -0.19"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="r_shoulder_1" pos="0 -0.15 0.22">
              <inertial pos="0 -0.02 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
              <joint name="r_shoulder_pitch" pos="0 0 0" axis="0 1 0" range="-3 1.5"/>
              <body name="r_shoulder_2" pos="0 -0.04 0">
                <inertial pos="0 0 -0.02" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
                <joint name="r_shoulder_roll" pos="0 0 0" axis="1 0 0" range="-2.5 0.3"/>
                <body name="r_upper_arm" pos="0 0 -0.04">
                  <inertial pos="0 0 -0.035" mass="0.6" diaginertia="0.00042875 0.00042875 0.0003675"/>
                  <joint name="r_shoulder_yaw" pos="0 0 0" axis="0 0 1" range="-1.5 1.5"/>
                  <body name="r_upper_arm_ft" pos="0 0 -0.07">
                    <inertial pos="0 0 -0.05" mass="0.9" diaginertia="0.00102563 0.00102563 0.00055125"/>
                    <body name="r_forearm" pos="0 0 -0.11">
                      <inertial pos="0 0 -0.085" mass="1" diaginertia="0.00263333 0.00263333 0.00045"/>
                      <joint name="r_elbow" pos="0 0 0" axis="0 1 0" range="-2.3 0"/>
                      <body name="r_forearm_skin" pos="0.03 0 -0.1"/>
                      <body name="r_hand" pos="0 0 -0.19"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="l_hip_1" pos="0 0.07 -0.05">
        <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.5" diaginertia="0.0004 0.000304167 0.000304167"/>
        <joint name="l_hip_pitch" pos="0 0 0" axis="0 1 0" range="-2 1"/>
        <body name="l_hip_2" pos="0 0 0">
          <inertial pos="0 0 -0.03" quat="0.5 0.5 -0.5 0.5" mass="0.5" diaginertia="0.0004 0.00035 0.00035"/>
          <joint name="l_hip_roll" pos="0 0 0" axis="1 0 0" range="-0.5 0.8"/>
          <body name="l_thigh" pos="0 0 -0.06">
            <inertial pos="0 0 -0.04" quat="0.5 0.5 -0.5 0.5" mass="1.4" diaginertia="0.00175 0.00162167 0.00162167"/>
            <joint name="l_hip_yaw" pos="0 0 0" axis="0 0 1" range="-0.8 0.8"/>
            <body name="l_thigh_ft" pos="0 0 -0.08">
              <inertial pos="0 0 -0.04" quat="0.5 0.5 -0.5 0.5" mass="1.6" diaginertia="0.002 0.00185333 0.00185333"/>
              <body name="l_shank" pos="0 0 -0.09">
                <inertial pos="0 0 -0.11" mass="1.8" diaginertia="0.00817125 0.00817125 0.0018225"/>
                <joint name="l_knee" pos="0 0 0" axis="0 1 0" range="0 2.3"/>
                <body name="l_ankle" pos="0 0 -0.22">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
                  <joint name="l_ankle_pitch" pos="0 0 0" axis="0 1 0" range="-1 1"/>
                  <body name="l_foot" pos="0 0 0">
                    <inertial pos="0.02 0 -0.04" quat="0 0.707107 0 0.707107" mass="0.9" diaginertia="0.0036075 0.00312 0.0007275"/>
                    <joint name="l_ankle_roll" pos="0 0 0" axis="1 0 0" range="-0.5 0.5"/>
                    <body name="l_sole" pos="0.02 0 -0.06"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="r_hip_1" pos="0 -0.07 -0.05">
        <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.5" diaginertia="0.0004 0.000304167 0.000304167"/>
        <joint name="r_hip_pitch" pos="0 0 0" axis="0 1 0" range="-2 1"/>
        <body name="r_hip_2" pos="0 0 0">
          <inertial pos="0 0 -0.03" quat="0.5 0.5 -0.5 0.5" mass="0.5" diaginertia="0.0004 0.00035 0.00035"/>
          <joint name="r_hip_roll" pos="0 0 0" axis="1 0 0" range="-0.8 0.5"/>
          <body name="r_thigh" pos="0 0 -0.06">
            <inertial pos="0 0 -0.04" quat="0.5 0.5 -0.5 0.5" mass="1.4" diaginertia="0.00175 0.00162167 0.00162167"/>
            <joint name="r_hip_yaw" pos="0 0 0" axis="0 0 1" range="-0.8 0.8"/>
            <body name="r_thigh_ft" pos="0 0 -0.08">
              <inertial pos="0 0 -0.04" quat="0.5 0.5 -0.5 0.5" mass="1.6" diaginertia="0.002 0.00185333 0.00185333"/>
              <body name="r_shank" pos="0 0 -0.09">
                <inertial pos="0 0 -0.11" mass="1.8" diaginertia="0.00817125 0.00817125 0.0018225"/>
                <joint name="r_knee" pos="0 0 0" axis="0 1 0" range="0 2.3"/>
                <body name="r_ankle" pos="0 0 -0.22">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.000135 0.0001075 0.0001075"/>
                  <joint name="r_ankle_pitch" pos="0 0 0" axis="0 1 0" range="-1 1"/>
                  <body name="r_foot" pos="0 0 0">
                    <inertial pos="0.02 0 -0.04" quat="0 0.707107 0 0.707107" mass="0.9" diaginertia="0.0036075 0.00312 0.0007275"/>
                    <joint name="r_ankle_roll" pos="0 0 0" axis="1 0 0" range="-0.5 0.5"/>
                    <body name="r_sole" pos="0.02 0 -0.06"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
