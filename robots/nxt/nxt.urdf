<?xml version="1.0"?>
<!-- LEGO Mindstorms NXT differential-drive robot (Wicaksono et al. 2011, sec. 3.2, Fig. 8), plausible geometry:
     base frame = midpoint of the wheel axle, x forward, z up.
     Chassis (NXT brick, two servo motors, four sensors lumped): 0.16 x 0.09 x 0.06 m, 0.55 kg.
     Two driven wheels: LEGO 56 mm x 22 mm tyres (radius 0.028 m), 0.03 kg each, track 0.12 m.
     Rear ball caster: sphere of radius 0.012 m, 0.10 m behind the axle (friction set to zero by the loader).
     Total mass 0.63 kg (an NXT two-wheeler with 4 sensors weighs about 0.6-0.8 kg). -->
<robot name="nxt">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.1 1"/></material>

  <link name="chassis">
    <inertial>
      <origin xyz="-0.04 0 0.025" rpy="0 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="5.36e-4" ixy="0" ixz="0" iyy="1.34e-3" iyz="0" izz="1.54e-3"/>
    </inertial>
    <visual>
      <origin xyz="-0.04 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.09 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <!-- ultrasonic sensors (visual only; the sensor model casts rays from these mounts) -->
    <visual>
      <origin xyz="0.035 0.035 0.072" rpy="0 0 0.349"/>
      <geometry><box size="0.03 0.045 0.025"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.035 -0.035 0.072" rpy="0 0 -0.349"/>
      <geometry><box size="0.03 0.045 0.025"/></geometry>
      <material name="orange"/>
    </visual>
    <!-- light sensors (visual only) -->
    <visual>
      <origin xyz="0.045 0.03 0.012" rpy="0 0 0.524"/>
      <geometry><box size="0.02 0.015 0.015"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0.045 -0.03 0.012" rpy="0 0 -0.524"/>
      <geometry><box size="0.02 0.015 0.015"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="-0.04 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.09 0.06"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="7.09e-6" ixy="0" ixz="0" iyy="1.18e-5" iyz="0" izz="7.09e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.028" length="0.022"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.028" length="0.022"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="chassis"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="7.09e-6" ixy="0" ixz="0" iyy="1.18e-5" iyz="0" izz="7.09e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.028" length="0.022"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.028" length="0.022"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="chassis"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="caster">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.15e-6" ixy="0" ixz="0" iyy="1.15e-6" iyz="0" izz="1.15e-6"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="chassis"/>
    <child link="caster"/>
    <origin xyz="-0.10 0 -0.016" rpy="0 0 0"/>
  </joint>
</robot>
