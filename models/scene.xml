<mujoco model="softsim_scene">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.01" integrator="discrete" cone="elliptic"/>

  <size nkey="1"/>

  <statistic extent="1.3873" center="0.0795 0 0.66855"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2"/>
    </default>
    <default class="collision">
      <geom group="3"/>
    </default>
  </default>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.32 0.34 0.38" rgb2="0.26 0.28 0.32" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
    <mesh name="nesf_wall" content_type="model/stl" file="meshes/nesf_wall.stl"/>
    <mesh name="nesf_pipe" content_type="model/stl" file="meshes/nesf_pipe.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" class="collision" size="2 2 0.05" type="plane" conaffinity="2" group="0" material="grid"/>
    <camera name="overview" quat="0.225719 0.142494 0.514448 0.814917" pos="0.82864 1.24857 1.3622"/>
    <camera name="side" quat="0 0 0.707107 0.707107" pos="0.0795 1.66476 0.66855"/>
    <camera name="axial" quat="0.707107 0 0 -0.707107" pos="0 0 1.6371" fovy="30"/>
    <light name="key" pos="0.6 -0.8 2.7871" dir="-0.379049 0.530669 -0.758098"/>
    <light name="fill" castshadow="false" pos="-0.8 0.6 2.2871" dir="0.530669 -0.379049 -0.758098" diffuse="0.35 0.35 0.4"/>
    <body name="nesf" pos="0 0 0.5371" quat="0 1 0 0">
      <site name="hole" size="0.003" rgba="0.1 0.9 0.9 1"/>
      <body name="nesf_wall">
        <geom name="hole_ring_0" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0206123 0 0.0025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_1" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.01991 0.00533487 0.0025" quat="0.991445 0 0 0.130526" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_2" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0178508 0.0103062 0.0025" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_3" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0145751 0.0145751 0.0025" quat="0.92388 0 0 0.382683" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_4" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0103062 0.0178508 0.0025" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_5" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.00533487 0.01991 0.0025" quat="0.793353 0 0 0.608761" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_6" class="collision" size="0.00561234 0.00345254 0.0025" pos="0 0.0206123 0.0025" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_7" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.00533487 0.01991 0.0025" quat="0.608761 0 0 0.793353" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_8" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0103062 0.0178508 0.0025" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_9" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0145751 0.0145751 0.0025" quat="0.382683 0 0 0.92388" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_10" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0178508 0.0103062 0.0025" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_11" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.01991 0.00533487 0.0025" quat="0.130526 0 0 0.991445" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_12" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0206123 0 0.0025" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_13" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.01991 -0.00533487 0.0025" quat="0.130526 0 0 -0.991445" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_14" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0178508 -0.0103062 0.0025" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_15" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0145751 -0.0145751 0.0025" quat="0.382683 0 0 -0.92388" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_16" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.0103062 -0.0178508 0.0025" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_17" class="collision" size="0.00561234 0.00345254 0.0025" pos="-0.00533487 -0.01991 0.0025" quat="0.608761 0 0 -0.793353" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_18" class="collision" size="0.00561234 0.00345254 0.0025" pos="0 -0.0206123 0.0025" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_19" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.00533487 -0.01991 0.0025" quat="0.793353 0 0 -0.608761" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_20" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0103062 -0.0178508 0.0025" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_21" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0145751 -0.0145751 0.0025" quat="0.92388 0 0 -0.382683" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_22" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.0178508 -0.0103062 0.0025" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="hole_ring_23" class="collision" size="0.00561234 0.00345254 0.0025" pos="0.01991 -0.00533487 0.0025" quat="0.991445 0 0 -0.130526" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="plate_px" class="collision" size="0.120935 0.1 0.0025" pos="0.138065 0 0.0025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="plate_nx" class="collision" size="0.0414353 0.1 0.0025" pos="-0.0585647 0 0.0025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="plate_py" class="collision" size="0.0171294 0.0414353 0.0025" pos="0 0.0585647 0.0025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="plate_ny" class="collision" size="0.0171294 0.0414353 0.0025" pos="0 -0.0585647 0.0025" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="nesf_wall_visual" class="visual" pos="-6.245e-16 0 -1.99493e-17" quat="1 0 0 0" type="mesh" rgba="0.7 0.7 0.75 1" mesh="nesf_wall"/>
      </body>
      <body name="nesf_enclosure">
        <geom name="enclosure_px" class="collision" size="0.002 0.1 0.24355" pos="0.261 0 0.24355" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="enclosure_px_visual" class="visual" size="0.002 0.1 0.24355" pos="0.261 0 0.24355" type="box" rgba="0.8 0.8 0.85 0.12"/>
        <geom name="enclosure_nx" class="collision" size="0.002 0.1 0.24355" pos="-0.102 0 0.24355" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="enclosure_nx_visual" class="visual" size="0.002 0.1 0.24355" pos="-0.102 0 0.24355" type="box" rgba="0.8 0.8 0.85 0.12"/>
        <geom name="enclosure_py" class="collision" size="0.1795 0.002 0.24355" pos="0.0795 0.102 0.24355" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="enclosure_py_visual" class="visual" size="0.1795 0.002 0.24355" pos="0.0795 0.102 0.24355" type="box" rgba="0.8 0.8 0.85 0.12"/>
        <geom name="enclosure_ny" class="collision" size="0.1795 0.002 0.24355" pos="0.0795 -0.102 0.24355" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="enclosure_ny_visual" class="visual" size="0.1795 0.002 0.24355" pos="0.0795 -0.102 0.24355" type="box" rgba="0.8 0.8 0.85 0.12"/>
        <geom name="enclosure_back" class="collision" size="0.1795 0.1 0.002" pos="0.0795 0 0.4891" type="box" conaffinity="2" friction="0.3" rgba="0.55 0.55 0.6 0.5"/>
        <geom name="enclosure_back_visual" class="visual" size="0.1795 0.1 0.002" pos="0.0795 0 0.4891" type="box" rgba="0.8 0.8 0.85 0.12"/>
      </body>
      <body name="nesf_pipe">
        <geom name="pipe_0_0" class="collision" size="0.002 0.00911027 0.010115" pos="0.032 0 0.014615" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_1" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 0.016 0.014615" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_2" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 0.0277128 0.014615" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_3" class="collision" size="0.002 0.00911027 0.010115" pos="0 0.032 0.014615" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_4" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 0.0277128 0.014615" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_5" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 0.016 0.014615" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_6" class="collision" size="0.002 0.00911027 0.010115" pos="-0.032 0 0.014615" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_7" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 -0.016 0.014615" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_8" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 -0.0277128 0.014615" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_9" class="collision" size="0.002 0.00911027 0.010115" pos="0 -0.032 0.014615" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_10" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 -0.0277128 0.014615" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_0_11" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 -0.016 0.014615" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_0" class="collision" size="0.002 0.00911027 0.010115" pos="0.032 0 0.0338449" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_1" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 0.016 0.0338449" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_2" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 0.0277128 0.0338449" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_3" class="collision" size="0.002 0.00911027 0.010115" pos="0 0.032 0.0338449" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_4" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 0.0277128 0.0338449" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_5" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 0.016 0.0338449" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_6" class="collision" size="0.002 0.00911027 0.010115" pos="-0.032 0 0.0338449" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_7" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 -0.016 0.0338449" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_8" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 -0.0277128 0.0338449" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_9" class="collision" size="0.002 0.00911027 0.010115" pos="0 -0.032 0.0338449" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_10" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 -0.0277128 0.0338449" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_1_11" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 -0.016 0.0338449" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_0" class="collision" size="0.002 0.00911027 0.010115" pos="0.032 0 0.0530749" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_1" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 0.016 0.0530749" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_2" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 0.0277128 0.0530749" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_3" class="collision" size="0.002 0.00911027 0.010115" pos="0 0.032 0.0530749" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_4" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 0.0277128 0.0530749" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_5" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 0.016 0.0530749" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_6" class="collision" size="0.002 0.00911027 0.010115" pos="-0.032 0 0.0530749" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_7" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 -0.016 0.0530749" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_8" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 -0.0277128 0.0530749" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_9" class="collision" size="0.002 0.00911027 0.010115" pos="0 -0.032 0.0530749" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_10" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 -0.0277128 0.0530749" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_2_11" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 -0.016 0.0530749" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_0" class="collision" size="0.002 0.00911027 0.010115" pos="0.032 0 0.0723049" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_1" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 0.016 0.0723049" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_2" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 0.0277128 0.0723049" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_3" class="collision" size="0.002 0.00911027 0.010115" pos="0 0.032 0.0723049" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_4" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 0.0277128 0.0723049" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_5" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 0.016 0.0723049" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_6" class="collision" size="0.002 0.00911027 0.010115" pos="-0.032 0 0.0723049" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_7" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 -0.016 0.0723049" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_8" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 -0.0277128 0.0723049" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_9" class="collision" size="0.002 0.00911027 0.010115" pos="0 -0.032 0.0723049" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_10" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 -0.0277128 0.0723049" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_3_11" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 -0.016 0.0723049" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_0" class="collision" size="0.002 0.00911027 0.010115" pos="0.032 0 0.0915348" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_1" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 0.016 0.0915348" quat="0.965926 0 0 0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_2" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 0.0277128 0.0915348" quat="0.866025 0 0 0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_3" class="collision" size="0.002 0.00911027 0.010115" pos="0 0.032 0.0915348" quat="0.707107 0 0 0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_4" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 0.0277128 0.0915348" quat="0.5 0 0 0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_5" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 0.016 0.0915348" quat="0.258819 0 0 0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_6" class="collision" size="0.002 0.00911027 0.010115" pos="-0.032 0 0.0915348" quat="0 0 0 1" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_7" class="collision" size="0.002 0.00911027 0.010115" pos="-0.0277128 -0.016 0.0915348" quat="0.258819 0 0 -0.965926" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_8" class="collision" size="0.002 0.00911027 0.010115" pos="-0.016 -0.0277128 0.0915348" quat="0.5 0 0 -0.866025" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_9" class="collision" size="0.002 0.00911027 0.010115" pos="0 -0.032 0.0915348" quat="0.707107 0 0 -0.707107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_10" class="collision" size="0.002 0.00911027 0.010115" pos="0.016 -0.0277128 0.0915348" quat="0.866025 0 0 -0.5" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_4_11" class="collision" size="0.002 0.00911027 0.010115" pos="0.0277128 -0.016 0.0915348" quat="0.965926 0 0 -0.258819" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0321504 0 0.109779" quat="0.999882 0 0.0153777 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0278652 0.016 0.109911" quat="0.965812 0.00398004 0.0148537 0.258788" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.016158 0.0277128 0.110271" quat="0.865923 0.00768884 0.0133175 0.499941" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.000165531 0.032 0.110763" quat="0.707023 0.0108737 0.0108737 0.707023" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_4" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0158269 0.0277128 0.111255" quat="0.499941 0.0133175 0.00768884 0.865923" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0275342 0.016 0.111615" quat="0.258788 0.0148537 0.00398004 0.965812" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0318193 0 0.111747" quat="0 0.0153777 0 0.999882" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0275342 -0.016 0.111615" quat="0.258788 -0.0148537 0.00398004 -0.965812" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_8" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0158269 -0.0277128 0.111255" quat="0.499941 -0.0133175 0.00768884 -0.865923" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.000165531 -0.032 0.110763" quat="0.707023 -0.0108737 0.0108737 -0.707023" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.016158 -0.0277128 0.110271" quat="0.865923 -0.00768884 0.0133175 -0.499941" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_5_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0278652 -0.016 0.109911" quat="0.965812 -0.00398004 0.0148537 -0.258788" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.033167 0 0.127219" quat="0.999082 0 0.0428366 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0288956 0.016 0.127586" quat="0.965039 0.0110869 0.0413769 0.258581" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0172258 0.0277128 0.128589" quat="0.86523 0.0214183 0.0370975 0.499541" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.00128448 0.032 0.129958" quat="0.706458 0.03029 0.03029 0.706458" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_4" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0146568 0.0277128 0.131328" quat="0.499541 0.0370975 0.0214183 0.86523" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0263266 0.016 0.13233" quat="0.258581 0.0413769 0.0110869 0.965039" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0305981 0 0.132697" quat="0 0.0428366 0 0.999082" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0263266 -0.016 0.13233" quat="0.258581 -0.0413769 0.0110869 -0.965039" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_8" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0146568 -0.0277128 0.131328" quat="0.499541 -0.0370975 0.0214183 -0.86523" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.00128448 -0.032 0.129958" quat="0.706458 -0.03029 0.03029 -0.706458" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0172258 -0.0277128 0.128589" quat="0.86523 -0.0214183 0.0370975 -0.499541" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_6_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0288956 -0.016 0.127586" quat="0.965039 -0.0110869 0.0413769 -0.258581" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0351399 0 0.144577" quat="0.997528 0 0.0702631 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.030895 0.016 0.145178" quat="0.963539 0.0181854 0.0678689 0.258179" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0192979 0.0277128 0.14682" quat="0.863885 0.0351316 0.0608496 0.498764" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.00345583 0.032 0.149063" quat="0.705359 0.0496835 0.0496835 0.705359" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_4" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0123862 0.0277128 0.151305" quat="0.498764 0.0608496 0.0351316 0.863885" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0239833 0.016 0.152947" quat="0.258179 0.0678689 0.0181854 0.963539" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0282282 0 0.153548" quat="0 0.0702631 0 0.997528" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0239833 -0.016 0.152947" quat="0.258179 -0.0678689 0.0181854 -0.963539" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_8" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0123862 -0.0277128 0.151305" quat="0.498764 -0.0608496 0.0351316 -0.863885" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.00345583 -0.032 0.149063" quat="0.705359 -0.0496835 0.0496835 -0.705359" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0192979 -0.0277128 0.14682" quat="0.863885 -0.0351316 0.0608496 -0.498764" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_7_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.030895 -0.016 0.145178" quat="0.963539 -0.0181854 0.0678689 -0.258179" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0380629 0 0.1618" quat="0.995222 0 0.0976366 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0338575 0.016 0.162633" quat="0.961311 0.0252702 0.0943097 0.257582" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.022368 0.0277128 0.16491" quat="0.861888 0.0488183 0.0845558 0.497611" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.00667304 0.032 0.168019" quat="0.703728 0.0690395 0.0690395 0.703728" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_4" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00902191 0.0277128 0.171129" quat="0.497611 0.0845558 0.0488183 0.861888" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0205114 0.016 0.173405" quat="0.257582 0.0943097 0.0252702 0.961311" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0247169 0 0.174238" quat="0 0.0976366 0 0.995222" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0205114 -0.016 0.173405" quat="0.257582 -0.0943097 0.0252702 -0.961311" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_8" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00902191 -0.0277128 0.171129" quat="0.497611 -0.0845558 0.0488183 -0.861888" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.00667304 -0.032 0.168019" quat="0.703728 -0.0690395 0.0690395 -0.703728" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.022368 -0.0277128 0.16491" quat="0.861888 -0.0488183 0.0845558 -0.497611" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_8_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0338575 -0.016 0.162633" quat="0.961311 -0.0252702 0.0943097 -0.257582" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0419274 0 0.178837" quat="0.992165 0 0.124936 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0377741 0.016 0.1799" quat="0.958358 0.0323359 0.120679 0.256791" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0264269 0.0277128 0.182804" quat="0.85924 0.0624682 0.108198 0.496082" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0109264 0.032 0.18677" quat="0.701566 0.0883434 0.0883434 0.701566" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_4" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00457412 0.0277128 0.190737" quat="0.496082 0.108198 0.0624682 0.85924" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0159213 0.016 0.193641" quat="0.256791 0.120679 0.0323359 0.958358" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0200746 0 0.194704" quat="0 0.124936 0 0.992165" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0159213 -0.016 0.193641" quat="0.256791 -0.120679 0.0323359 -0.958358" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_8" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00457412 -0.0277128 0.190737" quat="0.496082 -0.108198 0.0624682 -0.85924" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0109264 -0.032 0.18677" quat="0.701566 -0.0883434 0.0883434 -0.701566" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0264269 -0.0277128 0.182804" quat="0.85924 -0.0624682 0.108198 -0.496082" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_9_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0377741 -0.016 0.1799" quat="0.958358 -0.0323359 0.120679 -0.256791" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0467216 0 0.195636" quat="0.988359 0 0.152142 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0426329 0.016 0.196925" quat="0.954681 0.0393773 0.146958 0.255806" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0314623 0.0277128 0.200448" quat="0.855944 0.076071 0.131759 0.494179" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.016203 0.032 0.20526" quat="0.698875 0.107581 0.107581 0.698875" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.00094375 0.0277128 0.210071" quat="0.494179 0.131759 0.076071 0.855944" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0102268 0.016 0.213594" quat="0.255806 0.146958 0.0393773 0.954681" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0143155 0 0.214883" quat="0 0.152142 0 0.988359" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.0102268 -0.016 0.213594" quat="0.255806 -0.146958 0.0393773 -0.954681" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.00094375 -0.0277128 0.210071" quat="0.494179 -0.131759 0.076071 -0.855944" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.016203 -0.032 0.20526" quat="0.698875 -0.107581 0.107581 -0.698875" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0314623 -0.0277128 0.200448" quat="0.855944 -0.076071 0.131759 -0.494179" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_10_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0426329 -0.016 0.196925" quat="0.954681 -0.0393773 0.146958 -0.255806" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0524311 0 0.212146" quat="0.983807 0 0.179233 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0484194 0.016 0.213658" quat="0.950284 0.0463889 0.173126 0.254628" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0374591 0.0277128 0.217789" quat="0.852002 0.0896164 0.15522 0.491903" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0224871 0.032 0.223431" quat="0.695656 0.126737 0.126737 0.695656" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.00751506 0.0277128 0.229074" quat="0.491903 0.15522 0.0896164 0.852002" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_5" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00344522 0.016 0.233205" quat="0.254628 0.173126 0.0463889 0.950284" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_6" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00745696 0 0.234716" quat="0 0.179233 0 0.983807" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_7" class="collision" size="0.002 0.00911027 0.011049" pos="-0.00344522 -0.016 0.233205" quat="0.254628 -0.173126 0.0463889 -0.950284" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.00751506 -0.0277128 0.229074" quat="0.491903 -0.15522 0.0896164 -0.852002" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0224871 -0.032 0.223431" quat="0.695656 -0.126737 0.126737 -0.695656" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0374591 -0.0277128 0.217789" quat="0.852002 -0.0896164 0.15522 -0.491903" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_11_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0484194 -0.016 0.213658" quat="0.950284 -0.0463889 0.173126 -0.254628" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0590387 0 0.228318" quat="0.978512 0 0.206188 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.055116 0.016 0.230048" quat="0.94517 0.0533655 0.199163 0.253258" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0443991 0.0277128 0.234774" quat="0.847417 0.103094 0.178564 0.489256" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0297595 0.032 0.24123" quat="0.691913 0.145797 0.145797 0.691913" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.01512 0.0277128 0.247687" quat="0.489256 0.178564 0.103094 0.847417" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.00440306 0.016 0.252413" quat="0.253258 0.199163 0.0533655 0.94517" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.000480398 0 0.254143" quat="0 0.206188 0 0.978512" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.00440306 -0.016 0.252413" quat="0.253258 -0.199163 0.0533655 -0.94517" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.01512 -0.0277128 0.247687" quat="0.489256 -0.178564 0.103094 -0.847417" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0297595 -0.032 0.24123" quat="0.691913 -0.145797 0.145797 -0.691913" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0443991 -0.0277128 0.234774" quat="0.847417 -0.103094 0.178564 -0.489256" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_12_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.055116 -0.016 0.230048" quat="0.94517 -0.0533655 0.199163 -0.253258" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0665243 0 0.244102" quat="0.97248 0 0.232988 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0627026 0.016 0.246045" quat="0.939343 0.0603018 0.225049 0.251696" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0522614 0.0277128 0.251353" quat="0.842192 0.116494 0.201774 0.48624" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0379984 0.032 0.258603" quat="0.687647 0.164748 0.164748 0.687647" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0237355 0.0277128 0.265854" quat="0.48624 0.201774 0.116494 0.842192" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0132943 0.016 0.271162" quat="0.251696 0.225049 0.0603018 0.939343" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.00947259 0 0.273104" quat="0 0.232988 0 0.97248" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0132943 -0.016 0.271162" quat="0.251696 -0.225049 0.0603018 -0.939343" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0237355 -0.0277128 0.265854" quat="0.48624 -0.201774 0.116494 -0.842192" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0379984 -0.032 0.258603" quat="0.687647 -0.164748 0.164748 -0.687647" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0522614 -0.0277128 0.251353" quat="0.842192 -0.116494 0.201774 -0.48624" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_13_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0627026 -0.016 0.246045" quat="0.939343 -0.0603018 0.225049 -0.251696" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0748655 0 0.259452" quat="0.965713 0 0.259612 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0711562 0.016 0.261602" quat="0.932807 0.0671926 0.250766 0.249945" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0610222 0.0277128 0.267475" quat="0.836332 0.129806 0.224831 0.482856" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.047179 0.032 0.275498" quat="0.682862 0.183574 0.183574 0.682862" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0333357 0.0277128 0.28352" quat="0.482856 0.224831 0.129806 0.836332" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0232018 0.016 0.289393" quat="0.249945 0.250766 0.0671926 0.932807" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0194925 0 0.291543" quat="0 0.259612 0 0.965713" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0232018 -0.016 0.289393" quat="0.249945 -0.250766 0.0671926 -0.932807" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0333357 -0.0277128 0.28352" quat="0.482856 -0.224831 0.129806 -0.836332" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.047179 -0.032 0.275498" quat="0.682862 -0.183574 0.183574 -0.682862" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0610222 -0.0277128 0.267475" quat="0.836332 -0.129806 0.224831 -0.482856" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_14_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0711562 -0.016 0.261602" quat="0.932807 -0.0671926 0.250766 -0.249945" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.084037 0 0.274321" quat="0.958218 0 0.28604 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.0804513 0.016 0.276671" quat="0.925567 0.0740327 0.276294 0.248005" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0706552 0.0277128 0.283091" quat="0.829841 0.14302 0.247718 0.479109" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0572734 0.032 0.291862" quat="0.677562 0.202261 0.202261 0.677562" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0438916 0.0277128 0.300633" quat="0.479109 0.247718 0.14302 0.829841" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0340955 0.016 0.307054" quat="0.248005 0.276294 0.0740327 0.925567" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0305098 0 0.309404" quat="0 0.28604 0 0.958218" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0340955 -0.016 0.307054" quat="0.248005 -0.276294 0.0740327 -0.925567" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0438916 -0.0277128 0.300633" quat="0.479109 -0.247718 0.14302 -0.829841" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0572734 -0.032 0.291862" quat="0.677562 -0.202261 0.202261 -0.677562" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0706552 -0.0277128 0.283091" quat="0.829841 -0.14302 0.247718 -0.479109" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_15_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.0804513 -0.016 0.276671" quat="0.925567 -0.0740327 0.276294 -0.248005" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.0940111 0 0.288663" quat="0.949999 0 0.312253 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.09056 0.016 0.291206" quat="0.917629 0.080817 0.301613 0.245878" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0811312 0.0277128 0.298155" quat="0.822723 0.156126 0.270419 0.475" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0682513 0.032 0.307648" quat="0.671751 0.220796 0.220796 0.671751" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0553713 0.0277128 0.31714" quat="0.475 0.270419 0.156126 0.822723" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0459425 0.016 0.324089" quat="0.245878 0.301613 0.080817 0.917629" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0424914 0 0.326633" quat="0 0.312253 0 0.949999" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0459425 -0.016 0.324089" quat="0.245878 -0.301613 0.080817 -0.917629" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0553713 -0.0277128 0.31714" quat="0.475 -0.270419 0.156126 -0.822723" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0682513 -0.032 0.307648" quat="0.671751 -0.220796 0.220796 -0.671751" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0811312 -0.0277128 0.298155" quat="0.822723 -0.156126 0.270419 -0.475" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_16_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.09056 -0.016 0.291206" quat="0.917629 -0.080817 0.301613 -0.245878" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.104758 0 0.302436" quat="0.941064 0 0.338229 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.101452 0.016 0.305165" quat="0.908998 0.0875402 0.326705 0.243565" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.0924186 0.0277128 0.312621" quat="0.814985 0.169115 0.292915 0.470532" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0800794 0.032 0.322807" quat="0.665433 0.239164 0.239164 0.665433" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0677402 0.0277128 0.332992" quat="0.470532 0.292915 0.169115 0.814985" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0587072 0.016 0.340449" quat="0.243565 0.326705 0.0875402 0.908998" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.055401 0 0.343178" quat="0 0.338229 0 0.941064" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0587072 -0.016 0.340449" quat="0.243565 -0.326705 0.0875402 -0.908998" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0677402 -0.0277128 0.332992" quat="0.470532 -0.292915 0.169115 -0.814985" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0800794 -0.032 0.322807" quat="0.665433 -0.239164 0.239164 -0.665433" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.0924186 -0.0277128 0.312621" quat="0.814985 -0.169115 0.292915 -0.470532" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_17_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.101452 -0.016 0.305165" quat="0.908998 -0.0875402 0.326705 -0.243565" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.116245 0 0.315598" quat="0.931418 0 0.363951 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.113093 0.016 0.318505" quat="0.899681 0.0941974 0.35155 0.241069" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.104483 0.0277128 0.326446" quat="0.806632 0.181975 0.315191 0.465709" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.0927222 0.032 0.337293" quat="0.658612 0.257352 0.257352 0.658612" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0809609 0.0277128 0.348141" quat="0.465709 0.315191 0.181975 0.806632" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0723511 0.016 0.356082" quat="0.241069 0.35155 0.0941974 0.899681" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0691996 0 0.358989" quat="0 0.363951 0 0.931418" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0723511 -0.016 0.356082" quat="0.241069 -0.35155 0.0941974 -0.899681" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0809609 -0.0277128 0.348141" quat="0.465709 -0.315191 0.181975 -0.806632" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.0927222 -0.032 0.337293" quat="0.658612 -0.257352 0.257352 -0.658612" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.104483 -0.0277128 0.326446" quat="0.806632 -0.181975 0.315191 -0.465709" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_18_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.113093 -0.016 0.318505" quat="0.899681 -0.0941974 0.35155 -0.241069" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.128437 0 0.328109" quat="0.92107 0 0.389398 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.12545 0.016 0.331185" quat="0.889685 0.100784 0.376129 0.23839" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.117289 0.0277128 0.339586" quat="0.79767 0.194699 0.337228 0.460535" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.106141 0.032 0.351064" quat="0.651295 0.275346 0.275346 0.651295" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.0949936 0.0277128 0.362541" quat="0.460535 0.337228 0.194699 0.79767" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.0868328 0.016 0.370943" quat="0.23839 0.376129 0.100784 0.889685" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0838457 0 0.374018" quat="0 0.389398 0 0.92107" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.0868328 -0.016 0.370943" quat="0.23839 -0.376129 0.100784 -0.889685" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.0949936 -0.0277128 0.362541" quat="0.460535 -0.337228 0.194699 -0.79767" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.106141 -0.032 0.351064" quat="0.651295 -0.275346 0.275346 -0.651295" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.117289 -0.0277128 0.339586" quat="0.79767 -0.194699 0.337228 -0.460535" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_19_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.12545 -0.016 0.331185" quat="0.889685 -0.100784 0.376129 -0.23839" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.141298 0 0.339932" quat="0.910026 0 0.414551 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.138484 0.016 0.343167" quat="0.879018 0.107294 0.400425 0.235532" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.130797 0.0277128 0.352004" quat="0.788106 0.207275 0.359011 0.455013" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.120297 0.032 0.364076" quat="0.643486 0.293132 0.293132 0.643486" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.109796 0.0277128 0.376148" quat="0.455013 0.359011 0.207275 0.788106" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.102109 0.016 0.384986" quat="0.235532 0.400425 0.107294 0.879018" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.0992951 0 0.38822" quat="0 0.414551 0 0.910026" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.102109 -0.016 0.384986" quat="0.235532 -0.400425 0.107294 -0.879018" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.109796 -0.0277128 0.376148" quat="0.455013 -0.359011 0.207275 -0.788106" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.120297 -0.032 0.364076" quat="0.643486 -0.293132 0.293132 -0.643486" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.130797 -0.0277128 0.352004" quat="0.788106 -0.207275 0.359011 -0.455013" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_20_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.138484 -0.016 0.343167" quat="0.879018 -0.107294 0.400425 -0.235532" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.154789 0 0.351031" quat="0.898296 0 0.439391 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.152157 0.016 0.354415" quat="0.867687 0.113723 0.424419 0.232496" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.144967 0.0277128 0.363662" quat="0.777947 0.219695 0.380524 0.449148" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.135145 0.032 0.376292" quat="0.635191 0.310696 0.310696 0.635191" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.125323 0.0277128 0.388923" quat="0.449148 0.380524 0.219695 0.777947" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.118133 0.016 0.398169" quat="0.232496 0.424419 0.113723 0.867687" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.115501 0 0.401553" quat="0 0.439391 0 0.898296" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.118133 -0.016 0.398169" quat="0.232496 -0.424419 0.113723 -0.867687" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.125323 -0.0277128 0.388923" quat="0.449148 -0.380524 0.219695 -0.777947" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.135145 -0.032 0.376292" quat="0.635191 -0.310696 0.310696 -0.635191" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.144967 -0.0277128 0.363662" quat="0.777947 -0.219695 0.380524 -0.449148" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_21_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.152157 -0.016 0.354415" quat="0.867687 -0.113723 0.424419 -0.232496" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.168869 0 0.361372" quat="0.885888 0 0.463899 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.166427 0.016 0.364896" quat="0.855702 0.120066 0.448092 0.229285" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.159755 0.0277128 0.374523" quat="0.767201 0.23195 0.401749 0.442944" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.150642 0.032 0.387674" quat="0.626417 0.328026 0.328026 0.626417" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.141528 0.0277128 0.400825" quat="0.442944 0.401749 0.23195 0.767201" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.134857 0.016 0.410452" quat="0.229285 0.448092 0.120066 0.855702" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.132415 0 0.413976" quat="0 0.463899 0 0.885888" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.134857 -0.016 0.410452" quat="0.229285 -0.448092 0.120066 -0.855702" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.141528 -0.0277128 0.400825" quat="0.442944 -0.401749 0.23195 -0.767201" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.150642 -0.032 0.387674" quat="0.626417 -0.328026 0.328026 -0.626417" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.159755 -0.0277128 0.374523" quat="0.767201 -0.23195 0.401749 -0.442944" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_22_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.166427 -0.016 0.364896" quat="0.855702 -0.120066 0.448092 -0.229285" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_0" class="collision" size="0.002 0.00911027 0.011049" pos="0.183495 0 0.370925" quat="0.872811 0 0.488058 0" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_1" class="collision" size="0.002 0.00911027 0.011049" pos="0.181251 0.016 0.374577" quat="0.843071 0.126319 0.471428 0.2259" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_2" class="collision" size="0.002 0.00911027 0.011049" pos="0.175118 0.0277128 0.384556" quat="0.755877 0.244029 0.42267 0.436406" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_3" class="collision" size="0.002 0.00911027 0.011049" pos="0.16674 0.032 0.398188" quat="0.617171 0.345109 0.345109 0.617171" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_4" class="collision" size="0.002 0.00911027 0.011049" pos="0.158363 0.0277128 0.411819" quat="0.436406 0.42267 0.244029 0.755877" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_5" class="collision" size="0.002 0.00911027 0.011049" pos="0.15223 0.016 0.421798" quat="0.2259 0.471428 0.126319 0.843071" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_6" class="collision" size="0.002 0.00911027 0.011049" pos="0.149985 0 0.425451" quat="0 0.488058 0 0.872811" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_7" class="collision" size="0.002 0.00911027 0.011049" pos="0.15223 -0.016 0.421798" quat="0.2259 -0.471428 0.126319 -0.843071" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_8" class="collision" size="0.002 0.00911027 0.011049" pos="0.158363 -0.0277128 0.411819" quat="0.436406 -0.42267 0.244029 -0.755877" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_9" class="collision" size="0.002 0.00911027 0.011049" pos="0.16674 -0.032 0.398188" quat="0.617171 -0.345109 0.345109 -0.617171" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_10" class="collision" size="0.002 0.00911027 0.011049" pos="0.175118 -0.0277128 0.384556" quat="0.755877 -0.244029 0.42267 -0.436406" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="pipe_23_11" class="collision" size="0.002 0.00911027 0.011049" pos="0.181251 -0.016 0.374577" quat="0.843071 -0.126319 0.471428 -0.2259" type="box" conaffinity="2" friction="0.3" rgba="0.5 0.6 0.7 0.5"/>
        <geom name="nesf_pipe_visual" class="visual" pos="-1.17961e-16 -8.48183e-27 -6.10623e-16" quat="1 0 0 0" type="mesh" rgba="0.55 0.75 0.9 0.35" mesh="nesf_pipe"/>
      </body>
    </body>
    <body name="arm_mount" pos="0 0 1.2871" quat="0 1 0 0">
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
    <numeric name="softsim_nesf" size="4" data="0.03 0.005 24 0.0151294"/>
    <numeric name="softsim_arm" size="11" data="1 10 1 3 4 100000 0.05 0 0 0 0"/>
    <numeric name="softsim_hole_frame" size="12" data="1 0 0 0 -1 0 0 0 -1 0 0 0.5371"/>
    <text name="softsim_arm" data="fields=torsion,vertebrae_per_segment,links_per_vertebra,n_segments,tendons_per_segment,tendon_kp,damping_time,servo_damping_time,armature,actuator_tension,fixed_tendons; actuator=length; torsion=on; tendons=spatial"/>
  </custom>

  <keyframe>
    <key name="home" ctrl="0 0.25 0.25 0.25 0.25 0.5 0.5 0.5 0.5 0.75 0.75 0.75 0.75"/>
  </keyframe>
</mujoco>
