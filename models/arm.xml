<mujoco model="softsim_arm">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.01" integrator="discrete"/>

  <statistic extent="1" center="0 0 0.375"/>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2"/>
    </default>
    <default class="collision">
      <geom group="3"/>
    </default>
  </default>

  <worldbody>
    <body name="arm_mount">
      <geom name="arm_mount_visual" class="visual" size="0.02 0.004" pos="0 0 -0.01" type="cylinder" rgba="0.3 0.3 0.3 1"/>
      <body name="base">
        <inertial pos="0 0 6.79805e-05" mass="0.052396" diaginertia="2.09309e-06 2.09309e-06 4.04955e-06"/>
        <joint name="insertion" type="slide" range="0 0.75" damping="1" limited="true"/>
        <geom name="base_carriage_visual" class="visual" size="0.01625 0.005" pos="0 0 -0.0065" type="cylinder" rgba="0.25 0.25 0.3 1"/>
        <geom name="base_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
        <geom name="base_rod" class="visual" size="0.0015 0.00625" pos="0 0 0.00625" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
        <geom name="base_sleeve" class="collision" size="0.0125 0.00625" pos="0 0 0.00625" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
        <site name="base" size="0.002" rgba="0.1 0.8 0.1 1"/>
        <site name="base_t1_0" size="0.0008" pos="0.01 0 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_1" size="0.0008" pos="0 0.01 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_2" size="0.0008" pos="-0.01 0 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_3" size="0.0008" pos="0 -0.01 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_0" size="0.0008" pos="0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_1" size="0.0008" pos="0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_2" size="0.0008" pos="-0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_3" size="0.0008" pos="-0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_0" size="0.0008" pos="0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_1" size="0.0008" pos="0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_2" size="0.0008" pos="-0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_3" size="0.0008" pos="-0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <site name="base_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
        <body name="disc_s1_1" pos="0 0 0.025">
          <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
          <joint name="s1_j1_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
          <joint name="s1_j1_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
          <joint name="s1_j1_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
          <geom name="disc_s1_1_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
          <geom name="disc_s1_1_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
          <geom name="disc_s1_1_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
          <site name="disc_s1_1_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <site name="disc_s1_1_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
          <body name="disc_s1_2" pos="0 0 0.025">
            <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
            <joint name="s1_j2_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
            <joint name="s1_j2_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
            <joint name="s1_j2_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
            <geom name="disc_s1_2_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
            <geom name="disc_s1_2_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
            <geom name="disc_s1_2_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
            <site name="disc_s1_2_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <site name="disc_s1_2_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
            <body name="disc_s1_3" pos="0 0 0.025">
              <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
              <joint name="s1_j3_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
              <joint name="s1_j3_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
              <joint name="s1_j3_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
              <geom name="disc_s1_3_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
              <geom name="disc_s1_3_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
              <geom name="disc_s1_3_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
              <site name="disc_s1_3_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <site name="disc_s1_3_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
              <body name="disc_s1_4" pos="0 0 0.025">
                <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                <joint name="s1_j4_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                <joint name="s1_j4_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                <joint name="s1_j4_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                <geom name="disc_s1_4_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                <geom name="disc_s1_4_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                <geom name="disc_s1_4_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                <site name="disc_s1_4_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <site name="disc_s1_4_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                <body name="disc_s1_5" pos="0 0 0.025">
                  <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                  <joint name="s1_j5_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                  <joint name="s1_j5_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                  <joint name="s1_j5_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                  <geom name="disc_s1_5_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                  <geom name="disc_s1_5_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                  <geom name="disc_s1_5_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                  <site name="disc_s1_5_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <site name="disc_s1_5_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                  <body name="disc_s1_6" pos="0 0 0.025">
                    <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                    <joint name="s1_j6_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                    <joint name="s1_j6_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                    <joint name="s1_j6_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                    <geom name="disc_s1_6_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                    <geom name="disc_s1_6_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                    <geom name="disc_s1_6_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                    <site name="disc_s1_6_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <site name="disc_s1_6_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                    <body name="disc_s1_7" pos="0 0 0.025">
                      <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                      <joint name="s1_j7_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                      <joint name="s1_j7_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                      <joint name="s1_j7_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                      <geom name="disc_s1_7_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                      <geom name="disc_s1_7_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                      <geom name="disc_s1_7_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                      <site name="disc_s1_7_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <site name="disc_s1_7_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                      <body name="disc_s1_8" pos="0 0 0.025">
                        <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                        <joint name="s1_j8_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                        <joint name="s1_j8_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                        <joint name="s1_j8_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                        <geom name="disc_s1_8_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                        <geom name="disc_s1_8_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                        <geom name="disc_s1_8_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                        <site name="disc_s1_8_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <site name="disc_s1_8_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                        <body name="disc_s1_9" pos="0 0 0.025">
                          <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                          <joint name="s1_j9_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                          <joint name="s1_j9_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                          <joint name="s1_j9_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                          <geom name="disc_s1_9_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                          <geom name="disc_s1_9_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                          <geom name="disc_s1_9_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                          <site name="disc_s1_9_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_0_d" size="0.0008" pos="0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_1_d" size="0.0008" pos="0 0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_2_d" size="0.0008" pos="-0.01 0 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t1_3_d" size="0.0008" pos="0 -0.01 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <site name="disc_s1_9_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                          <body name="disc_s1_10" pos="0 0 0.025">
                            <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                            <joint name="s1_j10_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                            <joint name="s1_j10_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                            <joint name="s1_j10_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                            <geom name="disc_s1_10_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                            <geom name="disc_s1_10_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                            <geom name="disc_s1_10_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                            <site name="disc_s1_10_t1_0_p" size="0.0008" pos="0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_1_p" size="0.0008" pos="0 0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_2_p" size="0.0008" pos="-0.01 0 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_3_p" size="0.0008" pos="0 -0.01 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_0" size="0.0008" pos="0.01 0 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_1" size="0.0008" pos="0 0.01 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_2" size="0.0008" pos="-0.01 0 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t1_3" size="0.0008" pos="0 -0.01 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_0" size="0.0008" pos="0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_1" size="0.0008" pos="0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_2" size="0.0008" pos="-0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t2_3" size="0.0008" pos="-0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_0" size="0.0008" pos="0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_1" size="0.0008" pos="0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_2" size="0.0008" pos="-0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <site name="disc_s1_10_t3_3" size="0.0008" pos="-0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                            <body name="disc_s2_1" pos="0 0 0.025">
                              <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                              <joint name="s2_j1_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                              <joint name="s2_j1_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                              <joint name="s2_j1_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                              <geom name="disc_s2_1_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                              <geom name="disc_s2_1_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                              <geom name="disc_s2_1_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                              <site name="disc_s2_1_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <site name="disc_s2_1_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                              <body name="disc_s2_2" pos="0 0 0.025">
                                <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                <joint name="s2_j2_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                <joint name="s2_j2_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                <joint name="s2_j2_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                <geom name="disc_s2_2_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                <geom name="disc_s2_2_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                <geom name="disc_s2_2_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                <site name="disc_s2_2_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <site name="disc_s2_2_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                <body name="disc_s2_3" pos="0 0 0.025">
                                  <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                  <joint name="s2_j3_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                  <joint name="s2_j3_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                  <joint name="s2_j3_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                  <geom name="disc_s2_3_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                  <geom name="disc_s2_3_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                  <geom name="disc_s2_3_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                  <site name="disc_s2_3_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <site name="disc_s2_3_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                  <body name="disc_s2_4" pos="0 0 0.025">
                                    <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                    <joint name="s2_j4_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                    <joint name="s2_j4_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                    <joint name="s2_j4_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                    <geom name="disc_s2_4_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                    <geom name="disc_s2_4_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                    <geom name="disc_s2_4_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                    <site name="disc_s2_4_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <site name="disc_s2_4_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                    <body name="disc_s2_5" pos="0 0 0.025">
                                      <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                      <joint name="s2_j5_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                      <joint name="s2_j5_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                      <joint name="s2_j5_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                      <geom name="disc_s2_5_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                      <geom name="disc_s2_5_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                      <geom name="disc_s2_5_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                      <site name="disc_s2_5_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <site name="disc_s2_5_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                      <body name="disc_s2_6" pos="0 0 0.025">
                                        <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                        <joint name="s2_j6_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                        <joint name="s2_j6_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                        <joint name="s2_j6_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                        <geom name="disc_s2_6_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                        <geom name="disc_s2_6_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                        <geom name="disc_s2_6_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                        <site name="disc_s2_6_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <site name="disc_s2_6_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                        <body name="disc_s2_7" pos="0 0 0.025">
                                          <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                          <joint name="s2_j7_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                          <joint name="s2_j7_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                          <joint name="s2_j7_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                          <geom name="disc_s2_7_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                          <geom name="disc_s2_7_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                          <geom name="disc_s2_7_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                          <site name="disc_s2_7_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <site name="disc_s2_7_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                          <body name="disc_s2_8" pos="0 0 0.025">
                                            <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                            <joint name="s2_j8_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                            <joint name="s2_j8_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                            <joint name="s2_j8_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                            <geom name="disc_s2_8_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                            <geom name="disc_s2_8_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                            <geom name="disc_s2_8_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                            <site name="disc_s2_8_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <site name="disc_s2_8_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                            <body name="disc_s2_9" pos="0 0 0.025">
                                              <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                              <joint name="s2_j9_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                              <joint name="s2_j9_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                              <joint name="s2_j9_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                              <geom name="disc_s2_9_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                              <geom name="disc_s2_9_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                              <geom name="disc_s2_9_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                              <site name="disc_s2_9_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_0_d" size="0.0008" pos="0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_1_d" size="0.0008" pos="0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_2_d" size="0.0008" pos="-0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t2_3_d" size="0.0008" pos="-0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <site name="disc_s2_9_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                              <body name="disc_s2_10" pos="0 0 0.025">
                                                <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                <joint name="s2_j10_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                <joint name="s2_j10_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                <joint name="s2_j10_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                <geom name="disc_s2_10_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                <geom name="disc_s2_10_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                <geom name="disc_s2_10_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                <site name="disc_s2_10_t2_0_p" size="0.0008" pos="0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_1_p" size="0.0008" pos="0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_2_p" size="0.0008" pos="-0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_3_p" size="0.0008" pos="-0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_0" size="0.0008" pos="0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_1" size="0.0008" pos="0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_2" size="0.0008" pos="-0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t2_3" size="0.0008" pos="-0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_0" size="0.0008" pos="0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_1" size="0.0008" pos="0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_2" size="0.0008" pos="-0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <site name="disc_s2_10_t3_3" size="0.0008" pos="-0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                <body name="disc_s3_1" pos="0 0 0.025">
                                                  <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                  <joint name="s3_j1_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                  <joint name="s3_j1_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                  <joint name="s3_j1_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                  <geom name="disc_s3_1_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                  <geom name="disc_s3_1_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                  <geom name="disc_s3_1_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                  <site name="disc_s3_1_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <site name="disc_s3_1_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                  <body name="disc_s3_2" pos="0 0 0.025">
                                                    <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                    <joint name="s3_j2_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                    <joint name="s3_j2_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                    <joint name="s3_j2_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                    <geom name="disc_s3_2_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                    <geom name="disc_s3_2_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                    <geom name="disc_s3_2_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                    <site name="disc_s3_2_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <site name="disc_s3_2_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                    <body name="disc_s3_3" pos="0 0 0.025">
                                                      <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                      <joint name="s3_j3_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                      <joint name="s3_j3_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                      <joint name="s3_j3_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                      <geom name="disc_s3_3_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                      <geom name="disc_s3_3_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                      <geom name="disc_s3_3_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                      <site name="disc_s3_3_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <site name="disc_s3_3_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                      <body name="disc_s3_4" pos="0 0 0.025">
                                                        <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                        <joint name="s3_j4_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                        <joint name="s3_j4_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                        <joint name="s3_j4_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                        <geom name="disc_s3_4_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                        <geom name="disc_s3_4_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                        <geom name="disc_s3_4_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                        <site name="disc_s3_4_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <site name="disc_s3_4_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                        <body name="disc_s3_5" pos="0 0 0.025">
                                                          <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                          <joint name="s3_j5_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                          <joint name="s3_j5_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                          <joint name="s3_j5_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                          <geom name="disc_s3_5_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                          <geom name="disc_s3_5_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                          <geom name="disc_s3_5_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                          <site name="disc_s3_5_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <site name="disc_s3_5_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                          <body name="disc_s3_6" pos="0 0 0.025">
                                                            <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                            <joint name="s3_j6_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                            <joint name="s3_j6_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                            <joint name="s3_j6_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                            <geom name="disc_s3_6_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                            <geom name="disc_s3_6_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                            <geom name="disc_s3_6_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                            <site name="disc_s3_6_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <site name="disc_s3_6_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                            <body name="disc_s3_7" pos="0 0 0.025">
                                                              <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                              <joint name="s3_j7_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                              <joint name="s3_j7_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                              <joint name="s3_j7_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                              <geom name="disc_s3_7_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                              <geom name="disc_s3_7_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                              <geom name="disc_s3_7_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                              <site name="disc_s3_7_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <site name="disc_s3_7_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                              <body name="disc_s3_8" pos="0 0 0.025">
                                                                <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                                <joint name="s3_j8_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                                <joint name="s3_j8_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                                <joint name="s3_j8_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                                <geom name="disc_s3_8_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                                <geom name="disc_s3_8_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                                <geom name="disc_s3_8_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                                <site name="disc_s3_8_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <site name="disc_s3_8_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                <body name="disc_s3_9" pos="0 0 0.025">
                                                                  <inertial pos="0 0 0" mass="0.00296586" diaginertia="1.32706e-07 1.32706e-07 1.43942e-07"/>
                                                                  <joint name="s3_j9_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                                  <joint name="s3_j9_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                                  <joint name="s3_j9_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                                  <geom name="disc_s3_9_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                                  <geom name="disc_s3_9_rod" class="visual" size="0.0015 0.0125" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                                  <geom name="disc_s3_9_sleeve" class="collision" size="0.0125 0.0125" quat="0 1 0 0" type="capsule" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                                  <site name="disc_s3_9_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_0_d" size="0.0008" pos="0.005 -0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_1_d" size="0.0008" pos="0.00866025 0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_2_d" size="0.0008" pos="-0.005 0.00866025 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <site name="disc_s3_9_t3_3_d" size="0.0008" pos="-0.00866025 -0.005 0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                  <body name="disc_s3_10" pos="0 0 0.025">
                                                                    <inertial pos="0 0 -0.00148663" mass="0.00239596" diaginertia="9.74075e-08 9.74075e-08 1.43301e-07"/>
                                                                    <joint name="s3_j10_y" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="0 1 0"/>
                                                                    <joint name="s3_j10_x" stiffness="7.95216" damping="0.397608" pos="0 0 -0.0125" axis="1 0 0"/>
                                                                    <joint name="s3_j10_z" stiffness="5.97906" damping="0.298953" pos="0 0 -0.0125"/>
                                                                    <geom name="disc_s3_10_visual" class="visual" size="0.0125 0.0015" type="cylinder" rgba="0.85 0.55 0.2 1"/>
                                                                    <geom name="disc_s3_10_rod" class="visual" size="0.0015 0.00625" pos="0 0 -0.00625" quat="0 1 0 0" type="capsule" rgba="0.6 0.6 0.65 1"/>
                                                                    <geom name="disc_s3_10_sleeve" class="collision" size="0.0125" pos="0 0 -0.0125" contype="2" friction="0.3" rgba="0.3 0.5 0.9 0.3"/>
                                                                    <site name="disc_s3_10_t3_0_p" size="0.0008" pos="0.005 -0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_1_p" size="0.0008" pos="0.00866025 0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_2_p" size="0.0008" pos="-0.005 0.00866025 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_3_p" size="0.0008" pos="-0.00866025 -0.005 -0.0106899" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_0" size="0.0008" pos="0.005 -0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_1" size="0.0008" pos="0.00866025 0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_2" size="0.0008" pos="-0.005 0.00866025 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="disc_s3_10_t3_3" size="0.0008" pos="-0.00866025 -0.005 0" group="4" rgba="0.9 0.9 0.1 1"/>
                                                                    <site name="tip" size="0.002" rgba="0.9 0.1 0.1 1"/>
                                                                    <camera name="tip" quat="0 1 0 0" pos="0 0 0.0016" fovy="90"/>
                                                                  </body>
                                                                </body>
                                                              </body>
                                                            </body>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="tendon_s1_0" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.25">
      <site site="base_t1_0"/>
      <site site="base_t1_0_d"/>
      <site site="disc_s1_1_t1_0_p"/>
      <site site="disc_s1_1_t1_0_d"/>
      <site site="disc_s1_2_t1_0_p"/>
      <site site="disc_s1_2_t1_0_d"/>
      <site site="disc_s1_3_t1_0_p"/>
      <site site="disc_s1_3_t1_0_d"/>
      <site site="disc_s1_4_t1_0_p"/>
      <site site="disc_s1_4_t1_0_d"/>
      <site site="disc_s1_5_t1_0_p"/>
      <site site="disc_s1_5_t1_0_d"/>
      <site site="disc_s1_6_t1_0_p"/>
      <site site="disc_s1_6_t1_0_d"/>
      <site site="disc_s1_7_t1_0_p"/>
      <site site="disc_s1_7_t1_0_d"/>
      <site site="disc_s1_8_t1_0_p"/>
      <site site="disc_s1_8_t1_0_d"/>
      <site site="disc_s1_9_t1_0_p"/>
      <site site="disc_s1_9_t1_0_d"/>
      <site site="disc_s1_10_t1_0_p"/>
      <site site="disc_s1_10_t1_0"/>
    </spatial>
    <spatial name="tendon_s1_1" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.25">
      <site site="base_t1_1"/>
      <site site="base_t1_1_d"/>
      <site site="disc_s1_1_t1_1_p"/>
      <site site="disc_s1_1_t1_1_d"/>
      <site site="disc_s1_2_t1_1_p"/>
      <site site="disc_s1_2_t1_1_d"/>
      <site site="disc_s1_3_t1_1_p"/>
      <site site="disc_s1_3_t1_1_d"/>
      <site site="disc_s1_4_t1_1_p"/>
      <site site="disc_s1_4_t1_1_d"/>
      <site site="disc_s1_5_t1_1_p"/>
      <site site="disc_s1_5_t1_1_d"/>
      <site site="disc_s1_6_t1_1_p"/>
      <site site="disc_s1_6_t1_1_d"/>
      <site site="disc_s1_7_t1_1_p"/>
      <site site="disc_s1_7_t1_1_d"/>
      <site site="disc_s1_8_t1_1_p"/>
      <site site="disc_s1_8_t1_1_d"/>
      <site site="disc_s1_9_t1_1_p"/>
      <site site="disc_s1_9_t1_1_d"/>
      <site site="disc_s1_10_t1_1_p"/>
      <site site="disc_s1_10_t1_1"/>
    </spatial>
    <spatial name="tendon_s1_2" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.25">
      <site site="base_t1_2"/>
      <site site="base_t1_2_d"/>
      <site site="disc_s1_1_t1_2_p"/>
      <site site="disc_s1_1_t1_2_d"/>
      <site site="disc_s1_2_t1_2_p"/>
      <site site="disc_s1_2_t1_2_d"/>
      <site site="disc_s1_3_t1_2_p"/>
      <site site="disc_s1_3_t1_2_d"/>
      <site site="disc_s1_4_t1_2_p"/>
      <site site="disc_s1_4_t1_2_d"/>
      <site site="disc_s1_5_t1_2_p"/>
      <site site="disc_s1_5_t1_2_d"/>
      <site site="disc_s1_6_t1_2_p"/>
      <site site="disc_s1_6_t1_2_d"/>
      <site site="disc_s1_7_t1_2_p"/>
      <site site="disc_s1_7_t1_2_d"/>
      <site site="disc_s1_8_t1_2_p"/>
      <site site="disc_s1_8_t1_2_d"/>
      <site site="disc_s1_9_t1_2_p"/>
      <site site="disc_s1_9_t1_2_d"/>
      <site site="disc_s1_10_t1_2_p"/>
      <site site="disc_s1_10_t1_2"/>
    </spatial>
    <spatial name="tendon_s1_3" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.25">
      <site site="base_t1_3"/>
      <site site="base_t1_3_d"/>
      <site site="disc_s1_1_t1_3_p"/>
      <site site="disc_s1_1_t1_3_d"/>
      <site site="disc_s1_2_t1_3_p"/>
      <site site="disc_s1_2_t1_3_d"/>
      <site site="disc_s1_3_t1_3_p"/>
      <site site="disc_s1_3_t1_3_d"/>
      <site site="disc_s1_4_t1_3_p"/>
      <site site="disc_s1_4_t1_3_d"/>
      <site site="disc_s1_5_t1_3_p"/>
      <site site="disc_s1_5_t1_3_d"/>
      <site site="disc_s1_6_t1_3_p"/>
      <site site="disc_s1_6_t1_3_d"/>
      <site site="disc_s1_7_t1_3_p"/>
      <site site="disc_s1_7_t1_3_d"/>
      <site site="disc_s1_8_t1_3_p"/>
      <site site="disc_s1_8_t1_3_d"/>
      <site site="disc_s1_9_t1_3_p"/>
      <site site="disc_s1_9_t1_3_d"/>
      <site site="disc_s1_10_t1_3_p"/>
      <site site="disc_s1_10_t1_3"/>
    </spatial>
    <spatial name="tendon_s2_0" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.5">
      <site site="base_t2_0"/>
      <site site="base_t2_0_d"/>
      <site site="disc_s1_1_t2_0_p"/>
      <site site="disc_s1_1_t2_0_d"/>
      <site site="disc_s1_2_t2_0_p"/>
      <site site="disc_s1_2_t2_0_d"/>
      <site site="disc_s1_3_t2_0_p"/>
      <site site="disc_s1_3_t2_0_d"/>
      <site site="disc_s1_4_t2_0_p"/>
      <site site="disc_s1_4_t2_0_d"/>
      <site site="disc_s1_5_t2_0_p"/>
      <site site="disc_s1_5_t2_0_d"/>
      <site site="disc_s1_6_t2_0_p"/>
      <site site="disc_s1_6_t2_0_d"/>
      <site site="disc_s1_7_t2_0_p"/>
      <site site="disc_s1_7_t2_0_d"/>
      <site site="disc_s1_8_t2_0_p"/>
      <site site="disc_s1_8_t2_0_d"/>
      <site site="disc_s1_9_t2_0_p"/>
      <site site="disc_s1_9_t2_0_d"/>
      <site site="disc_s1_10_t2_0_p"/>
      <site site="disc_s1_10_t2_0_d"/>
      <site site="disc_s2_1_t2_0_p"/>
      <site site="disc_s2_1_t2_0_d"/>
      <site site="disc_s2_2_t2_0_p"/>
      <site site="disc_s2_2_t2_0_d"/>
      <site site="disc_s2_3_t2_0_p"/>
      <site site="disc_s2_3_t2_0_d"/>
      <site site="disc_s2_4_t2_0_p"/>
      <site site="disc_s2_4_t2_0_d"/>
      <site site="disc_s2_5_t2_0_p"/>
      <site site="disc_s2_5_t2_0_d"/>
      <site site="disc_s2_6_t2_0_p"/>
      <site site="disc_s2_6_t2_0_d"/>
      <site site="disc_s2_7_t2_0_p"/>
      <site site="disc_s2_7_t2_0_d"/>
      <site site="disc_s2_8_t2_0_p"/>
      <site site="disc_s2_8_t2_0_d"/>
      <site site="disc_s2_9_t2_0_p"/>
      <site site="disc_s2_9_t2_0_d"/>
      <site site="disc_s2_10_t2_0_p"/>
      <site site="disc_s2_10_t2_0"/>
    </spatial>
    <spatial name="tendon_s2_1" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.5">
      <site site="base_t2_1"/>
      <site site="base_t2_1_d"/>
      <site site="disc_s1_1_t2_1_p"/>
      <site site="disc_s1_1_t2_1_d"/>
      <site site="disc_s1_2_t2_1_p"/>
      <site site="disc_s1_2_t2_1_d"/>
      <site site="disc_s1_3_t2_1_p"/>
      <site site="disc_s1_3_t2_1_d"/>
      <site site="disc_s1_4_t2_1_p"/>
      <site site="disc_s1_4_t2_1_d"/>
      <site site="disc_s1_5_t2_1_p"/>
      <site site="disc_s1_5_t2_1_d"/>
      <site site="disc_s1_6_t2_1_p"/>
      <site site="disc_s1_6_t2_1_d"/>
      <site site="disc_s1_7_t2_1_p"/>
      <site site="disc_s1_7_t2_1_d"/>
      <site site="disc_s1_8_t2_1_p"/>
      <site site="disc_s1_8_t2_1_d"/>
      <site site="disc_s1_9_t2_1_p"/>
      <site site="disc_s1_9_t2_1_d"/>
      <site site="disc_s1_10_t2_1_p"/>
      <site site="disc_s1_10_t2_1_d"/>
      <site site="disc_s2_1_t2_1_p"/>
      <site site="disc_s2_1_t2_1_d"/>
      <site site="disc_s2_2_t2_1_p"/>
      <site site="disc_s2_2_t2_1_d"/>
      <site site="disc_s2_3_t2_1_p"/>
      <site site="disc_s2_3_t2_1_d"/>
      <site site="disc_s2_4_t2_1_p"/>
      <site site="disc_s2_4_t2_1_d"/>
      <site site="disc_s2_5_t2_1_p"/>
      <site site="disc_s2_5_t2_1_d"/>
      <site site="disc_s2_6_t2_1_p"/>
      <site site="disc_s2_6_t2_1_d"/>
      <site site="disc_s2_7_t2_1_p"/>
      <site site="disc_s2_7_t2_1_d"/>
      <site site="disc_s2_8_t2_1_p"/>
      <site site="disc_s2_8_t2_1_d"/>
      <site site="disc_s2_9_t2_1_p"/>
      <site site="disc_s2_9_t2_1_d"/>
      <site site="disc_s2_10_t2_1_p"/>
      <site site="disc_s2_10_t2_1"/>
    </spatial>
    <spatial name="tendon_s2_2" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.5">
      <site site="base_t2_2"/>
      <site site="base_t2_2_d"/>
      <site site="disc_s1_1_t2_2_p"/>
      <site site="disc_s1_1_t2_2_d"/>
      <site site="disc_s1_2_t2_2_p"/>
      <site site="disc_s1_2_t2_2_d"/>
      <site site="disc_s1_3_t2_2_p"/>
      <site site="disc_s1_3_t2_2_d"/>
      <site site="disc_s1_4_t2_2_p"/>
      <site site="disc_s1_4_t2_2_d"/>
      <site site="disc_s1_5_t2_2_p"/>
      <site site="disc_s1_5_t2_2_d"/>
      <site site="disc_s1_6_t2_2_p"/>
      <site site="disc_s1_6_t2_2_d"/>
      <site site="disc_s1_7_t2_2_p"/>
      <site site="disc_s1_7_t2_2_d"/>
      <site site="disc_s1_8_t2_2_p"/>
      <site site="disc_s1_8_t2_2_d"/>
      <site site="disc_s1_9_t2_2_p"/>
      <site site="disc_s1_9_t2_2_d"/>
      <site site="disc_s1_10_t2_2_p"/>
      <site site="disc_s1_10_t2_2_d"/>
      <site site="disc_s2_1_t2_2_p"/>
      <site site="disc_s2_1_t2_2_d"/>
      <site site="disc_s2_2_t2_2_p"/>
      <site site="disc_s2_2_t2_2_d"/>
      <site site="disc_s2_3_t2_2_p"/>
      <site site="disc_s2_3_t2_2_d"/>
      <site site="disc_s2_4_t2_2_p"/>
      <site site="disc_s2_4_t2_2_d"/>
      <site site="disc_s2_5_t2_2_p"/>
      <site site="disc_s2_5_t2_2_d"/>
      <site site="disc_s2_6_t2_2_p"/>
      <site site="disc_s2_6_t2_2_d"/>
      <site site="disc_s2_7_t2_2_p"/>
      <site site="disc_s2_7_t2_2_d"/>
      <site site="disc_s2_8_t2_2_p"/>
      <site site="disc_s2_8_t2_2_d"/>
      <site site="disc_s2_9_t2_2_p"/>
      <site site="disc_s2_9_t2_2_d"/>
      <site site="disc_s2_10_t2_2_p"/>
      <site site="disc_s2_10_t2_2"/>
    </spatial>
    <spatial name="tendon_s2_3" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.5">
      <site site="base_t2_3"/>
      <site site="base_t2_3_d"/>
      <site site="disc_s1_1_t2_3_p"/>
      <site site="disc_s1_1_t2_3_d"/>
      <site site="disc_s1_2_t2_3_p"/>
      <site site="disc_s1_2_t2_3_d"/>
      <site site="disc_s1_3_t2_3_p"/>
      <site site="disc_s1_3_t2_3_d"/>
      <site site="disc_s1_4_t2_3_p"/>
      <site site="disc_s1_4_t2_3_d"/>
      <site site="disc_s1_5_t2_3_p"/>
      <site site="disc_s1_5_t2_3_d"/>
      <site site="disc_s1_6_t2_3_p"/>
      <site site="disc_s1_6_t2_3_d"/>
      <site site="disc_s1_7_t2_3_p"/>
      <site site="disc_s1_7_t2_3_d"/>
      <site site="disc_s1_8_t2_3_p"/>
      <site site="disc_s1_8_t2_3_d"/>
      <site site="disc_s1_9_t2_3_p"/>
      <site site="disc_s1_9_t2_3_d"/>
      <site site="disc_s1_10_t2_3_p"/>
      <site site="disc_s1_10_t2_3_d"/>
      <site site="disc_s2_1_t2_3_p"/>
      <site site="disc_s2_1_t2_3_d"/>
      <site site="disc_s2_2_t2_3_p"/>
      <site site="disc_s2_2_t2_3_d"/>
      <site site="disc_s2_3_t2_3_p"/>
      <site site="disc_s2_3_t2_3_d"/>
      <site site="disc_s2_4_t2_3_p"/>
      <site site="disc_s2_4_t2_3_d"/>
      <site site="disc_s2_5_t2_3_p"/>
      <site site="disc_s2_5_t2_3_d"/>
      <site site="disc_s2_6_t2_3_p"/>
      <site site="disc_s2_6_t2_3_d"/>
      <site site="disc_s2_7_t2_3_p"/>
      <site site="disc_s2_7_t2_3_d"/>
      <site site="disc_s2_8_t2_3_p"/>
      <site site="disc_s2_8_t2_3_d"/>
      <site site="disc_s2_9_t2_3_p"/>
      <site site="disc_s2_9_t2_3_d"/>
      <site site="disc_s2_10_t2_3_p"/>
      <site site="disc_s2_10_t2_3"/>
    </spatial>
    <spatial name="tendon_s3_0" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.75">
      <site site="base_t3_0"/>
      <site site="base_t3_0_d"/>
      <site site="disc_s1_1_t3_0_p"/>
      <site site="disc_s1_1_t3_0_d"/>
      <site site="disc_s1_2_t3_0_p"/>
      <site site="disc_s1_2_t3_0_d"/>
      <site site="disc_s1_3_t3_0_p"/>
      <site site="disc_s1_3_t3_0_d"/>
      <site site="disc_s1_4_t3_0_p"/>
      <site site="disc_s1_4_t3_0_d"/>
      <site site="disc_s1_5_t3_0_p"/>
      <site site="disc_s1_5_t3_0_d"/>
      <site site="disc_s1_6_t3_0_p"/>
      <site site="disc_s1_6_t3_0_d"/>
      <site site="disc_s1_7_t3_0_p"/>
      <site site="disc_s1_7_t3_0_d"/>
      <site site="disc_s1_8_t3_0_p"/>
      <site site="disc_s1_8_t3_0_d"/>
      <site site="disc_s1_9_t3_0_p"/>
      <site site="disc_s1_9_t3_0_d"/>
      <site site="disc_s1_10_t3_0_p"/>
      <site site="disc_s1_10_t3_0_d"/>
      <site site="disc_s2_1_t3_0_p"/>
      <site site="disc_s2_1_t3_0_d"/>
      <site site="disc_s2_2_t3_0_p"/>
      <site site="disc_s2_2_t3_0_d"/>
      <site site="disc_s2_3_t3_0_p"/>
      <site site="disc_s2_3_t3_0_d"/>
      <site site="disc_s2_4_t3_0_p"/>
      <site site="disc_s2_4_t3_0_d"/>
      <site site="disc_s2_5_t3_0_p"/>
      <site site="disc_s2_5_t3_0_d"/>
      <site site="disc_s2_6_t3_0_p"/>
      <site site="disc_s2_6_t3_0_d"/>
      <site site="disc_s2_7_t3_0_p"/>
      <site site="disc_s2_7_t3_0_d"/>
      <site site="disc_s2_8_t3_0_p"/>
      <site site="disc_s2_8_t3_0_d"/>
      <site site="disc_s2_9_t3_0_p"/>
      <site site="disc_s2_9_t3_0_d"/>
      <site site="disc_s2_10_t3_0_p"/>
      <site site="disc_s2_10_t3_0_d"/>
      <site site="disc_s3_1_t3_0_p"/>
      <site site="disc_s3_1_t3_0_d"/>
      <site site="disc_s3_2_t3_0_p"/>
      <site site="disc_s3_2_t3_0_d"/>
      <site site="disc_s3_3_t3_0_p"/>
      <site site="disc_s3_3_t3_0_d"/>
      <site site="disc_s3_4_t3_0_p"/>
      <site site="disc_s3_4_t3_0_d"/>
      <site site="disc_s3_5_t3_0_p"/>
      <site site="disc_s3_5_t3_0_d"/>
      <site site="disc_s3_6_t3_0_p"/>
      <site site="disc_s3_6_t3_0_d"/>
      <site site="disc_s3_7_t3_0_p"/>
      <site site="disc_s3_7_t3_0_d"/>
      <site site="disc_s3_8_t3_0_p"/>
      <site site="disc_s3_8_t3_0_d"/>
      <site site="disc_s3_9_t3_0_p"/>
      <site site="disc_s3_9_t3_0_d"/>
      <site site="disc_s3_10_t3_0_p"/>
      <site site="disc_s3_10_t3_0"/>
    </spatial>
    <spatial name="tendon_s3_1" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.75">
      <site site="base_t3_1"/>
      <site site="base_t3_1_d"/>
      <site site="disc_s1_1_t3_1_p"/>
      <site site="disc_s1_1_t3_1_d"/>
      <site site="disc_s1_2_t3_1_p"/>
      <site site="disc_s1_2_t3_1_d"/>
      <site site="disc_s1_3_t3_1_p"/>
      <site site="disc_s1_3_t3_1_d"/>
      <site site="disc_s1_4_t3_1_p"/>
      <site site="disc_s1_4_t3_1_d"/>
      <site site="disc_s1_5_t3_1_p"/>
      <site site="disc_s1_5_t3_1_d"/>
      <site site="disc_s1_6_t3_1_p"/>
      <site site="disc_s1_6_t3_1_d"/>
      <site site="disc_s1_7_t3_1_p"/>
      <site site="disc_s1_7_t3_1_d"/>
      <site site="disc_s1_8_t3_1_p"/>
      <site site="disc_s1_8_t3_1_d"/>
      <site site="disc_s1_9_t3_1_p"/>
      <site site="disc_s1_9_t3_1_d"/>
      <site site="disc_s1_10_t3_1_p"/>
      <site site="disc_s1_10_t3_1_d"/>
      <site site="disc_s2_1_t3_1_p"/>
      <site site="disc_s2_1_t3_1_d"/>
      <site site="disc_s2_2_t3_1_p"/>
      <site site="disc_s2_2_t3_1_d"/>
      <site site="disc_s2_3_t3_1_p"/>
      <site site="disc_s2_3_t3_1_d"/>
      <site site="disc_s2_4_t3_1_p"/>
      <site site="disc_s2_4_t3_1_d"/>
      <site site="disc_s2_5_t3_1_p"/>
      <site site="disc_s2_5_t3_1_d"/>
      <site site="disc_s2_6_t3_1_p"/>
      <site site="disc_s2_6_t3_1_d"/>
      <site site="disc_s2_7_t3_1_p"/>
      <site site="disc_s2_7_t3_1_d"/>
      <site site="disc_s2_8_t3_1_p"/>
      <site site="disc_s2_8_t3_1_d"/>
      <site site="disc_s2_9_t3_1_p"/>
      <site site="disc_s2_9_t3_1_d"/>
      <site site="disc_s2_10_t3_1_p"/>
      <site site="disc_s2_10_t3_1_d"/>
      <site site="disc_s3_1_t3_1_p"/>
      <site site="disc_s3_1_t3_1_d"/>
      <site site="disc_s3_2_t3_1_p"/>
      <site site="disc_s3_2_t3_1_d"/>
      <site site="disc_s3_3_t3_1_p"/>
      <site site="disc_s3_3_t3_1_d"/>
      <site site="disc_s3_4_t3_1_p"/>
      <site site="disc_s3_4_t3_1_d"/>
      <site site="disc_s3_5_t3_1_p"/>
      <site site="disc_s3_5_t3_1_d"/>
      <site site="disc_s3_6_t3_1_p"/>
      <site site="disc_s3_6_t3_1_d"/>
      <site site="disc_s3_7_t3_1_p"/>
      <site site="disc_s3_7_t3_1_d"/>
      <site site="disc_s3_8_t3_1_p"/>
      <site site="disc_s3_8_t3_1_d"/>
      <site site="disc_s3_9_t3_1_p"/>
      <site site="disc_s3_9_t3_1_d"/>
      <site site="disc_s3_10_t3_1_p"/>
      <site site="disc_s3_10_t3_1"/>
    </spatial>
    <spatial name="tendon_s3_2" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.75">
      <site site="base_t3_2"/>
      <site site="base_t3_2_d"/>
      <site site="disc_s1_1_t3_2_p"/>
      <site site="disc_s1_1_t3_2_d"/>
      <site site="disc_s1_2_t3_2_p"/>
      <site site="disc_s1_2_t3_2_d"/>
      <site site="disc_s1_3_t3_2_p"/>
      <site site="disc_s1_3_t3_2_d"/>
      <site site="disc_s1_4_t3_2_p"/>
      <site site="disc_s1_4_t3_2_d"/>
      <site site="disc_s1_5_t3_2_p"/>
      <site site="disc_s1_5_t3_2_d"/>
      <site site="disc_s1_6_t3_2_p"/>
      <site site="disc_s1_6_t3_2_d"/>
      <site site="disc_s1_7_t3_2_p"/>
      <site site="disc_s1_7_t3_2_d"/>
      <site site="disc_s1_8_t3_2_p"/>
      <site site="disc_s1_8_t3_2_d"/>
      <site site="disc_s1_9_t3_2_p"/>
      <site site="disc_s1_9_t3_2_d"/>
      <site site="disc_s1_10_t3_2_p"/>
      <site site="disc_s1_10_t3_2_d"/>
      <site site="disc_s2_1_t3_2_p"/>
      <site site="disc_s2_1_t3_2_d"/>
      <site site="disc_s2_2_t3_2_p"/>
      <site site="disc_s2_2_t3_2_d"/>
      <site site="disc_s2_3_t3_2_p"/>
      <site site="disc_s2_3_t3_2_d"/>
      <site site="disc_s2_4_t3_2_p"/>
      <site site="disc_s2_4_t3_2_d"/>
      <site site="disc_s2_5_t3_2_p"/>
      <site site="disc_s2_5_t3_2_d"/>
      <site site="disc_s2_6_t3_2_p"/>
      <site site="disc_s2_6_t3_2_d"/>
      <site site="disc_s2_7_t3_2_p"/>
      <site site="disc_s2_7_t3_2_d"/>
      <site site="disc_s2_8_t3_2_p"/>
      <site site="disc_s2_8_t3_2_d"/>
      <site site="disc_s2_9_t3_2_p"/>
      <site site="disc_s2_9_t3_2_d"/>
      <site site="disc_s2_10_t3_2_p"/>
      <site site="disc_s2_10_t3_2_d"/>
      <site site="disc_s3_1_t3_2_p"/>
      <site site="disc_s3_1_t3_2_d"/>
      <site site="disc_s3_2_t3_2_p"/>
      <site site="disc_s3_2_t3_2_d"/>
      <site site="disc_s3_3_t3_2_p"/>
      <site site="disc_s3_3_t3_2_d"/>
      <site site="disc_s3_4_t3_2_p"/>
      <site site="disc_s3_4_t3_2_d"/>
      <site site="disc_s3_5_t3_2_p"/>
      <site site="disc_s3_5_t3_2_d"/>
      <site site="disc_s3_6_t3_2_p"/>
      <site site="disc_s3_6_t3_2_d"/>
      <site site="disc_s3_7_t3_2_p"/>
      <site site="disc_s3_7_t3_2_d"/>
      <site site="disc_s3_8_t3_2_p"/>
      <site site="disc_s3_8_t3_2_d"/>
      <site site="disc_s3_9_t3_2_p"/>
      <site site="disc_s3_9_t3_2_d"/>
      <site site="disc_s3_10_t3_2_p"/>
      <site site="disc_s3_10_t3_2"/>
    </spatial>
    <spatial name="tendon_s3_3" width="0.0006" rgba="0.95 0.95 0.95 1" springlength="0.75">
      <site site="base_t3_3"/>
      <site site="base_t3_3_d"/>
      <site site="disc_s1_1_t3_3_p"/>
      <site site="disc_s1_1_t3_3_d"/>
      <site site="disc_s1_2_t3_3_p"/>
      <site site="disc_s1_2_t3_3_d"/>
      <site site="disc_s1_3_t3_3_p"/>
      <site site="disc_s1_3_t3_3_d"/>
      <site site="disc_s1_4_t3_3_p"/>
      <site site="disc_s1_4_t3_3_d"/>
      <site site="disc_s1_5_t3_3_p"/>
      <site site="disc_s1_5_t3_3_d"/>
      <site site="disc_s1_6_t3_3_p"/>
      <site site="disc_s1_6_t3_3_d"/>
      <site site="disc_s1_7_t3_3_p"/>
      <site site="disc_s1_7_t3_3_d"/>
      <site site="disc_s1_8_t3_3_p"/>
      <site site="disc_s1_8_t3_3_d"/>
      <site site="disc_s1_9_t3_3_p"/>
      <site site="disc_s1_9_t3_3_d"/>
      <site site="disc_s1_10_t3_3_p"/>
      <site site="disc_s1_10_t3_3_d"/>
      <site site="disc_s2_1_t3_3_p"/>
      <site site="disc_s2_1_t3_3_d"/>
      <site site="disc_s2_2_t3_3_p"/>
      <site site="disc_s2_2_t3_3_d"/>
      <site site="disc_s2_3_t3_3_p"/>
      <site site="disc_s2_3_t3_3_d"/>
      <site site="disc_s2_4_t3_3_p"/>
      <site site="disc_s2_4_t3_3_d"/>
      <site site="disc_s2_5_t3_3_p"/>
      <site site="disc_s2_5_t3_3_d"/>
      <site site="disc_s2_6_t3_3_p"/>
      <site site="disc_s2_6_t3_3_d"/>
      <site site="disc_s2_7_t3_3_p"/>
      <site site="disc_s2_7_t3_3_d"/>
      <site site="disc_s2_8_t3_3_p"/>
      <site site="disc_s2_8_t3_3_d"/>
      <site site="disc_s2_9_t3_3_p"/>
      <site site="disc_s2_9_t3_3_d"/>
      <site site="disc_s2_10_t3_3_p"/>
      <site site="disc_s2_10_t3_3_d"/>
      <site site="disc_s3_1_t3_3_p"/>
      <site site="disc_s3_1_t3_3_d"/>
      <site site="disc_s3_2_t3_3_p"/>
      <site site="disc_s3_2_t3_3_d"/>
      <site site="disc_s3_3_t3_3_p"/>
      <site site="disc_s3_3_t3_3_d"/>
      <site site="disc_s3_4_t3_3_p"/>
      <site site="disc_s3_4_t3_3_d"/>
      <site site="disc_s3_5_t3_3_p"/>
      <site site="disc_s3_5_t3_3_d"/>
      <site site="disc_s3_6_t3_3_p"/>
      <site site="disc_s3_6_t3_3_d"/>
      <site site="disc_s3_7_t3_3_p"/>
      <site site="disc_s3_7_t3_3_d"/>
      <site site="disc_s3_8_t3_3_p"/>
      <site site="disc_s3_8_t3_3_d"/>
      <site site="disc_s3_9_t3_3_p"/>
      <site site="disc_s3_9_t3_3_d"/>
      <site site="disc_s3_10_t3_3_p"/>
      <site site="disc_s3_10_t3_3"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="insertion" joint="insertion" ctrlrange="0 0.75" ctrllimited="true" forcelimited="true" forcerange="-200 200" input="pos" biastype="affine" gainprm="2000" biasprm="0 -2000 -33.5621"/>
    <general name="tendon_s1_0" tendon="tendon_s1_0" ctrlrange="0.226962 0.273038" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s1_1" tendon="tendon_s1_1" ctrlrange="0.226962 0.273038" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s1_2" tendon="tendon_s1_2" ctrlrange="0.226962 0.273038" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s1_3" tendon="tendon_s1_3" ctrlrange="0.226962 0.273038" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s2_0" tendon="tendon_s2_0" ctrlrange="0.453923 0.546077" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s2_1" tendon="tendon_s2_1" ctrlrange="0.453923 0.546077" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s2_2" tendon="tendon_s2_2" ctrlrange="0.453923 0.546077" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s2_3" tendon="tendon_s2_3" ctrlrange="0.453923 0.546077" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s3_0" tendon="tendon_s3_0" ctrlrange="0.680885 0.819115" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s3_1" tendon="tendon_s3_1" ctrlrange="0.680885 0.819115" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s3_2" tendon="tendon_s3_2" ctrlrange="0.680885 0.819115" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
    <general name="tendon_s3_3" tendon="tendon_s3_3" ctrlrange="0.680885 0.819115" ctrllimited="true" forcelimited="true" forcerange="-200 0" input="pos" biastype="affine" gainprm="100000" biasprm="0 -100000"/>
  </actuator>

  <sensor>

    <tendonpos tendon="tendon_s1_0" name="tendon_s1_0_length"/>

    <actuatorfrc actuator="tendon_s1_0" name="tendon_s1_0_force"/>

    <tendonpos tendon="tendon_s1_1" name="tendon_s1_1_length"/>

    <actuatorfrc actuator="tendon_s1_1" name="tendon_s1_1_force"/>

    <tendonpos tendon="tendon_s1_2" name="tendon_s1_2_length"/>

    <actuatorfrc actuator="tendon_s1_2" name="tendon_s1_2_force"/>

    <tendonpos tendon="tendon_s1_3" name="tendon_s1_3_length"/>

    <actuatorfrc actuator="tendon_s1_3" name="tendon_s1_3_force"/>

    <tendonpos tendon="tendon_s2_0" name="tendon_s2_0_length"/>

    <actuatorfrc actuator="tendon_s2_0" name="tendon_s2_0_force"/>

    <tendonpos tendon="tendon_s2_1" name="tendon_s2_1_length"/>

    <actuatorfrc actuator="tendon_s2_1" name="tendon_s2_1_force"/>

    <tendonpos tendon="tendon_s2_2" name="tendon_s2_2_length"/>

    <actuatorfrc actuator="tendon_s2_2" name="tendon_s2_2_force"/>

    <tendonpos tendon="tendon_s2_3" name="tendon_s2_3_length"/>

    <actuatorfrc actuator="tendon_s2_3" name="tendon_s2_3_force"/>

    <tendonpos tendon="tendon_s3_0" name="tendon_s3_0_length"/>

    <actuatorfrc actuator="tendon_s3_0" name="tendon_s3_0_force"/>

    <tendonpos tendon="tendon_s3_1" name="tendon_s3_1_length"/>

    <actuatorfrc actuator="tendon_s3_1" name="tendon_s3_1_force"/>

    <tendonpos tendon="tendon_s3_2" name="tendon_s3_2_length"/>

    <actuatorfrc actuator="tendon_s3_2" name="tendon_s3_2_force"/>

    <tendonpos tendon="tendon_s3_3" name="tendon_s3_3_length"/>

    <actuatorfrc actuator="tendon_s3_3" name="tendon_s3_3_force"/>
  </sensor>

  <custom>
    <numeric name="softsim_arm" size="11" data="1 10 1 3 4 100000 0.05 0 0 0 0"/>
    <text name="softsim_arm" data="fields=torsion,vertebrae_per_segment,links_per_vertebra,n_segments,tendons_per_segment,tendon_kp,damping_time,servo_damping_time,armature,actuator_tension,fixed_tendons; actuator=length; torsion=on; tendons=spatial"/>
  </custom>
</mujoco>
