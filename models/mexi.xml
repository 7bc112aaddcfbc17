<!-- MEXI, the emotional robot head of C-LAB Paderborn, as a MuJoCo 2.2.2 model.
     Frames, units and joint conventions: docs/model.md. Servo calibration (pulse <-> angle,
     joint ranges): config/servos.yaml; a test checks that the ranges here agree with it.
     World frame: z up, the head looks along +x, +y is the head's left. Angles in radians. -->
<mujoco model="mexi">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
  <size nuserdata="0"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="2048"/>
    <map znear="0.002" zfar="40"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
  </visual>

  <default>
    <!-- visual parts never collide: the joint ranges and the firmware keep the mechanics apart -->
    <geom contype="0" conaffinity="0" condim="1"/>
    <!-- SG90-class micro servo: stall torque 0.18 N m, 0.1 s/60 deg (no-load 10.5 rad/s);
         back-EMF as joint damping b = tau_stall / omega_noload -->
    <default class="micro">
      <joint damping="0.0172" armature="0.0001" frictionloss="0.001"/>
      <general gaintype="fixed" gainprm="5" biastype="affine" biasprm="0 -5 -0.03"
               forcerange="-0.18 0.18"/>
    </default>
    <!-- MG996R-class neck servo: stall torque 1.0 N m, 0.17 s/60 deg (no-load 6.2 rad/s) -->
    <default class="neck">
      <joint damping="0.162" armature="0.002" frictionloss="0.01"/>
      <general gaintype="fixed" gainprm="40" biastype="affine" biasprm="0 -40 -0.6"
               forcerange="-1.0 1.0"/>
    </default>
    <default class="led">
      <geom type="box" size="0.004 0.009 0.005" material="led" rgba="0.05 0.05 0.08 1"/>
    </default>
  </default>

  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.42 0.44 0.47" rgb2="0.33 0.35 0.38"
             width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="8 8" texuniform="false" reflectance="0"/>
    <material name="wall" rgba="0.78 0.8 0.82 1"/>
    <material name="wood" rgba="0.3 0.32 0.36 1"/>
    <material name="skin" rgba="0.35 0.62 0.85 1" specular="0.2" shininess="0.3"/>
    <material name="ear_in" rgba="0.95 0.55 0.6 1"/>
    <material name="metal" rgba="0.3 0.3 0.32 1" specular="0.5"/>
    <material name="eyeball" rgba="0.97 0.97 0.95 1" specular="0.6" shininess="0.8"/>
    <material name="iris" rgba="0.1 0.1 0.12 1"/>
    <material name="lip" rgba="0.75 0.12 0.15 1"/>
    <material name="led" emission="1" rgba="1 1 1 1"/>
  </asset>

  <worldbody>
    <light name="ceiling" pos="1.0 0 3.0" dir="-0.2 0 -1" directional="false" diffuse="0.6 0.6 0.6"
           specular="0.1 0.1 0.1" castshadow="false" attenuation="1 0 0"/>
    <light name="window" pos="2 2 2.5" dir="-0.5 -0.5 -0.7" directional="true" diffuse="0.35 0.35 0.33"
           specular="0 0 0" castshadow="false"/>

    <!-- the room: floor, two walls, a table the head stands on -->
    <geom name="floor" type="plane" size="6 6 0.1" material="floor"/>
    <geom name="wall_back" type="box" pos="5 0 1.5" size="0.05 6 1.5" material="wall"/>
    <geom name="wall_left" type="box" pos="0 5 1.5" size="6 0.05 1.5" material="wall"/>
    <geom name="wall_right" type="box" pos="0 -5 1.5" size="6 0.05 1.5" material="wall"/>
    <geom name="wall_behind" type="box" pos="-3 0 1.5" size="0.05 6 1.5" material="wall"/>
    <geom name="ceiling" type="box" pos="1 0 3.0" size="6 6 0.05" material="wall"/>
    <geom name="table" type="box" pos="-0.05 0 0.1" size="0.25 0.3 0.1" material="wood"/>
    <geom name="pedestal" type="cylinder" pos="0 0 0.225" size="0.04 0.025" material="metal"/>

    <!-- cameras that film the head for videos and the gallery -->
    <camera name="front" pos="0.95 0 0.52" xyaxes="0 1 0 -0.12 0 1" fovy="34"/>
    <camera name="three_quarter" pos="0.7 0.45 0.62" xyaxes="-0.54 0.84 0 -0.2 -0.13 0.97" fovy="36"/>

    <body name="neck_base" pos="0 0 0.25">
      <inertial pos="0 0 0.02" mass="0.08" diaginertia="4e-5 4e-5 4e-5"/>
      <joint name="neck_pan" class="neck" type="hinge" axis="0 0 1" range="-1.0 1.0"/>
      <geom type="cylinder" size="0.035 0.012" pos="0 0 0.012" material="metal"/>
      <body name="neck" pos="0 0 0.024">
        <inertial pos="0 0 0.05" mass="0.1" diaginertia="1e-4 1e-4 2e-5"/>
        <!-- draw: the whole neck leans forward (+) or back at its base -->
        <joint name="neck_draw" class="neck" type="hinge" axis="0 1 0" range="-0.3 0.3"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.1" size="0.022" material="metal"/>
        <body name="head" pos="0 0 0.1">
          <inertial pos="0 0 0.08" mass="0.45" diaginertia="0.0022 0.0020 0.0022"/>
          <!-- tilt: + looks up -->
          <joint name="neck_tilt" class="neck" type="hinge" axis="0 -1 0" range="-0.4 0.4"/>
          <geom name="skull" type="ellipsoid" size="0.1 0.125 0.105" pos="0 0 0.085" material="skin"/>
          <geom name="snout" type="ellipsoid" size="0.04 0.09 0.045" pos="0.07 0 0.035" material="skin"/>
          <geom name="nose" type="sphere" size="0.016" pos="0.112 0 0.07" rgba="0.2 0.2 0.25 1"/>
          <site name="speaker" type="sphere" size="0.006" pos="0.105 0 0.03" rgba="0.1 0.1 0.1 1"/>
          <site name="mic_left" type="cylinder" size="0.006 0.003" pos="0 0.124 0.06"
                zaxis="0 1 0" rgba="0.15 0.15 0.15 1"/>
          <site name="mic_right" type="cylinder" size="0.006 0.003" pos="0 -0.124 0.06"
                zaxis="0 -1 0" rgba="0.15 0.15 0.15 1"/>

          <!-- eyes: pan (+ left) then tilt (+ up); the camera looks along the eye's +x -->
          <body name="eye_left" pos="0.082 0.045 0.105">
            <inertial pos="0 0 0" mass="0.01" diaginertia="2e-6 2e-6 2e-6"/>
            <joint name="eye_left_pan" class="micro" type="hinge" axis="0 0 1" range="-0.6 0.6"/>
            <joint name="eye_left_tilt" class="micro" type="hinge" axis="0 -1 0" range="-0.5 0.5"/>
            <geom type="sphere" size="0.024" material="eyeball"/>
            <geom type="ellipsoid" size="0.004 0.011 0.011" pos="0.022 0 0" material="iris"/>
            <camera name="eye_left" pos="0.027 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
          </body>
          <body name="eye_right" pos="0.082 -0.045 0.105">
            <inertial pos="0 0 0" mass="0.01" diaginertia="2e-6 2e-6 2e-6"/>
            <joint name="eye_right_pan" class="micro" type="hinge" axis="0 0 1" range="-0.6 0.6"/>
            <joint name="eye_right_tilt" class="micro" type="hinge" axis="0 -1 0" range="-0.5 0.5"/>
            <geom type="sphere" size="0.024" material="eyeball"/>
            <geom type="ellipsoid" size="0.004 0.011 0.011" pos="0.022 0 0" material="iris"/>
            <camera name="eye_right" pos="0.027 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
          </body>

          <!-- LED-matrix eyebrows: 4 blocks a brow, inner to outer; colours set at run time -->
          <body name="brow_left" pos="0.088 0.047 0.148" euler="0 -0.35 0">
            <geom name="brow_left_0" class="led" pos="0 -0.027 0"/>
            <geom name="brow_left_1" class="led" pos="0 -0.009 0"/>
            <geom name="brow_left_2" class="led" pos="0 0.009 0"/>
            <geom name="brow_left_3" class="led" pos="0 0.027 0"/>
          </body>
          <body name="brow_right" pos="0.088 -0.047 0.148" euler="0 -0.35 0">
            <geom name="brow_right_0" class="led" pos="0 0.027 0"/>
            <geom name="brow_right_1" class="led" pos="0 0.009 0"/>
            <geom name="brow_right_2" class="led" pos="0 -0.009 0"/>
            <geom name="brow_right_3" class="led" pos="0 -0.027 0"/>
          </body>

          <!-- big ears: turn (+ opening faces forward) then tilt (+ droops outward) -->
          <body name="ear_left" pos="-0.01 0.1 0.16">
            <inertial pos="0 0.03 0.06" mass="0.02" diaginertia="3e-5 3e-5 1e-5"/>
            <joint name="ear_left_turn" class="micro" type="hinge" axis="0 0 1" range="-0.5 0.5"/>
            <joint name="ear_left_tilt" class="micro" type="hinge" axis="-1 0 0" range="-0.8 0.8"/>
            <geom type="ellipsoid" size="0.012 0.05 0.085" pos="0 0.035 0.07" euler="0.45 0 0" material="skin"/>
            <geom type="ellipsoid" size="0.004 0.036 0.065" pos="0.01 0.035 0.072" euler="0.45 0 0" material="ear_in"/>
          </body>
          <body name="ear_right" pos="-0.01 -0.1 0.16">
            <inertial pos="0 -0.03 0.06" mass="0.02" diaginertia="3e-5 3e-5 1e-5"/>
            <joint name="ear_right_turn" class="micro" type="hinge" axis="0 0 -1" range="-0.5 0.5"/>
            <joint name="ear_right_tilt" class="micro" type="hinge" axis="1 0 0" range="-0.8 0.8"/>
            <geom type="ellipsoid" size="0.012 0.05 0.085" pos="0 -0.035 0.07" euler="-0.45 0 0" material="skin"/>
            <geom type="ellipsoid" size="0.004 0.036 0.065" pos="0.01 -0.035 0.072" euler="-0.45 0 0" material="ear_in"/>
          </body>

          <!-- broad mouth: four half-lips hinged at the mouth's centre line; + lifts the corner -->
          <body name="mouth_upper_left" pos="0.108 0 0.03">
            <inertial pos="0 0.035 0" mass="0.008" diaginertia="4e-6 1e-6 4e-6"/>
            <joint name="mouth_upper_left" class="micro" type="hinge" axis="1 0 0" range="-0.6 0.6"/>
            <geom type="capsule" fromto="0 0.004 0 -0.012 0.075 0" size="0.007" material="lip"/>
          </body>
          <body name="mouth_upper_right" pos="0.108 0 0.03">
            <inertial pos="0 -0.035 0" mass="0.008" diaginertia="4e-6 1e-6 4e-6"/>
            <joint name="mouth_upper_right" class="micro" type="hinge" axis="-1 0 0" range="-0.6 0.6"/>
            <geom type="capsule" fromto="0 -0.004 0 -0.012 -0.075 0" size="0.007" material="lip"/>
          </body>
          <body name="mouth_lower_left" pos="0.104 0 0.006">
            <inertial pos="0 0.035 0" mass="0.008" diaginertia="4e-6 1e-6 4e-6"/>
            <joint name="mouth_lower_left" class="micro" type="hinge" axis="1 0 0" range="-0.6 0.6"/>
            <geom type="capsule" fromto="0 0.004 0 -0.012 0.072 0" size="0.007" material="lip"/>
          </body>
          <body name="mouth_lower_right" pos="0.104 0 0.006">
            <inertial pos="0 -0.035 0" mass="0.008" diaginertia="4e-6 1e-6 4e-6"/>
            <joint name="mouth_lower_right" class="micro" type="hinge" axis="-1 0 0" range="-0.6 0.6"/>
            <geom type="capsule" fromto="0 -0.004 0 -0.012 -0.072 0" size="0.007" material="lip"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- one hobby servo per joint, in SPEC §2 order (= Maestro channel order) -->
  <actuator>
    <general name="neck_pan" class="neck" joint="neck_pan" ctrlrange="-1.0 1.0"/>
    <general name="neck_tilt" class="neck" joint="neck_tilt" ctrlrange="-0.4 0.4"/>
    <general name="neck_draw" class="neck" joint="neck_draw" ctrlrange="-0.3 0.3"/>
    <general name="eye_left_pan" class="micro" joint="eye_left_pan" ctrlrange="-0.6 0.6"/>
    <general name="eye_left_tilt" class="micro" joint="eye_left_tilt" ctrlrange="-0.5 0.5"/>
    <general name="eye_right_pan" class="micro" joint="eye_right_pan" ctrlrange="-0.6 0.6"/>
    <general name="eye_right_tilt" class="micro" joint="eye_right_tilt" ctrlrange="-0.5 0.5"/>
    <general name="ear_left_turn" class="micro" joint="ear_left_turn" ctrlrange="-0.5 0.5"/>
    <general name="ear_left_tilt" class="micro" joint="ear_left_tilt" ctrlrange="-0.8 0.8"/>
    <general name="ear_right_turn" class="micro" joint="ear_right_turn" ctrlrange="-0.5 0.5"/>
    <general name="ear_right_tilt" class="micro" joint="ear_right_tilt" ctrlrange="-0.8 0.8"/>
    <general name="mouth_upper_left" class="micro" joint="mouth_upper_left" ctrlrange="-0.6 0.6"/>
    <general name="mouth_upper_right" class="micro" joint="mouth_upper_right" ctrlrange="-0.6 0.6"/>
    <general name="mouth_lower_left" class="micro" joint="mouth_lower_left" ctrlrange="-0.6 0.6"/>
    <general name="mouth_lower_right" class="micro" joint="mouth_lower_right" ctrlrange="-0.6 0.6"/>
  </actuator>
</mujoco>
