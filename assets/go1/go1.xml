<!-- hipan: our own MJCF model of the Unitree Go1, written from the published figures in
     ../shared/reference/unitree-go1.md (kinematics, masses, inertias, joint ranges, torque
     limits, primitive collision geoms). Joint order (legged_gym): FL, FR, RL, RR x hip, thigh, calf.
     The markers hipan:assets / hipan:world / hipan:floor let the scene builder put a world in. -->
<mujoco model="go1">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" cone="elliptic" impratio="100" iterations="20"/>
  <size njmax="300" nconmax="100"/>
  <default>
    <!-- no passive joint damping: the pd controller's kd (0.5, legged_gym's gains) is the joint's
         damping. menagerie's damping 1/2 belongs to its kp = 100 position actuators; under kp = 20 it
         left a 2 hz leg swing at 27 % of its commanded amplitude (docs/simulation.md, "Joint damping"). -->
    <joint armature="0.01" frictionloss="0.2"/>
    <!-- robot geoms take priority in contacts, so their (randomised) friction and solref apply -->
    <geom contype="1" conaffinity="2" condim="3" priority="1" group="1" friction="0.8 0.02 0.01"/>
    <default class="world"><geom contype="2" conaffinity="1" group="0" rgba="0.6 0.6 0.6 1"/></default>
  </default>
  <asset>
    <!-- hipan:assets -->
  </asset>
  <worldbody>
    <!-- hipan:floor -->
    <geom name="floor" class="world" type="plane" size="0 0 0.05"/>
    <!-- /hipan:floor -->
    <!-- hipan:world -->
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <body name="trunk" pos="0 0 0.32">
      <freejoint name="root"/>
      <inertial pos="0.0223 0.002 -0.0005" quat="-0.00342 0.70520 0.00011 0.70900" mass="5.204"
                diaginertia="0.0716565 0.0630105 0.0168101"/>
      <geom name="trunk" type="box" size="0.125 0.04 0.057" rgba="0.2 0.2 0.25 1"/>
      <geom name="trunk_left" type="cylinder" size="0.058 0.125" pos="0 0.04 0" quat="0.70710678 0 0.70710678 0" rgba="0.2 0.2 0.25 1"/>
      <geom name="trunk_right" type="cylinder" size="0.058 0.125" pos="0 -0.04 0" quat="0.70710678 0 0.70710678 0" rgba="0.2 0.2 0.25 1"/>
      <body name="FL_hip" pos="0.18810 0.04675 0">
        <inertial pos="-0.0049166 -0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000734064 0.000468438 0.000398719"/>
        <joint name="FL_hip_joint" axis="1 0 0" range="-0.863 0.863" damping="0"/>
        <geom name="FL_hip" type="cylinder" size="0.046 0.02" pos="0 0.045 0" quat="0.70710678 0.70710678 0 0" rgba="0.3 0.3 0.35 1"/>
        <body name="FL_thigh" pos="0 0.08 0">
          <inertial pos="-0.00304722 -0.019315 -0.0305004" mass="1.009" diaginertia="0.00478717 0.00460903 0.000709268"/>
          <joint name="FL_thigh_joint" axis="0 1 0" range="-0.686 4.501" damping="0"/>
          <geom name="FL_thigh" type="capsule" size="0.015" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <joint name="FL_calf_joint" axis="0 1 0" range="-2.818 -0.888" damping="0"/>
            <geom name="FL_calf" type="capsule" size="0.01" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
            <geom name="FL_foot" type="sphere" size="0.023" pos="0 0 -0.213" friction="0.8 0.02 0.01" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.18810 -0.04675 0">
        <inertial pos="-0.0049166 0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000734064 0.000468438 0.000398719"/>
        <joint name="FR_hip_joint" axis="1 0 0" range="-0.863 0.863" damping="0"/>
        <geom name="FR_hip" type="cylinder" size="0.046 0.02" pos="0 -0.045 0" quat="0.70710678 0.70710678 0 0" rgba="0.3 0.3 0.35 1"/>
        <body name="FR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.00304722 0.019315 -0.0305004" mass="1.009" diaginertia="0.00478717 0.00460903 0.000709268"/>
          <joint name="FR_thigh_joint" axis="0 1 0" range="-0.686 4.501" damping="0"/>
          <geom name="FR_thigh" type="capsule" size="0.015" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <joint name="FR_calf_joint" axis="0 1 0" range="-2.818 -0.888" damping="0"/>
            <geom name="FR_calf" type="capsule" size="0.01" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
            <geom name="FR_foot" type="sphere" size="0.023" pos="0 0 -0.213" friction="0.8 0.02 0.01" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.18810 0.04675 0">
        <inertial pos="0.0049166 -0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000734064 0.000468438 0.000398719"/>
        <joint name="RL_hip_joint" axis="1 0 0" range="-0.863 0.863" damping="0"/>
        <geom name="RL_hip" type="cylinder" size="0.046 0.02" pos="0 0.045 0" quat="0.70710678 0.70710678 0 0" rgba="0.3 0.3 0.35 1"/>
        <body name="RL_thigh" pos="0 0.08 0">
          <inertial pos="-0.00304722 -0.019315 -0.0305004" mass="1.009" diaginertia="0.00478717 0.00460903 0.000709268"/>
          <joint name="RL_thigh_joint" axis="0 1 0" range="-0.686 4.501" damping="0"/>
          <geom name="RL_thigh" type="capsule" size="0.015" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <joint name="RL_calf_joint" axis="0 1 0" range="-2.818 -0.888" damping="0"/>
            <geom name="RL_calf" type="capsule" size="0.01" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
            <geom name="RL_foot" type="sphere" size="0.023" pos="0 0 -0.213" friction="0.8 0.02 0.01" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.18810 -0.04675 0">
        <inertial pos="0.0049166 0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000734064 0.000468438 0.000398719"/>
        <joint name="RR_hip_joint" axis="1 0 0" range="-0.863 0.863" damping="0"/>
        <geom name="RR_hip" type="cylinder" size="0.046 0.02" pos="0 -0.045 0" quat="0.70710678 0.70710678 0 0" rgba="0.3 0.3 0.35 1"/>
        <body name="RR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.00304722 0.019315 -0.0305004" mass="1.009" diaginertia="0.00478717 0.00460903 0.000709268"/>
          <joint name="RR_thigh_joint" axis="0 1 0" range="-0.686 4.501" damping="0"/>
          <geom name="RR_thigh" type="capsule" size="0.015" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="0.00149767 0.00148468 3.58427e-05"/>
            <joint name="RR_calf_joint" axis="0 1 0" range="-2.818 -0.888" damping="0"/>
            <geom name="RR_calf" type="capsule" size="0.01" fromto="0 0 0 0 0 -0.2" rgba="0.3 0.3 0.35 1"/>
            <geom name="RR_foot" type="sphere" size="0.023" pos="0 0 -0.213" friction="0.8 0.02 0.01" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="FL_hip" joint="FL_hip_joint" ctrlrange="-23.7 23.7"/>
    <motor name="FL_thigh" joint="FL_thigh_joint" ctrlrange="-23.7 23.7"/>
    <motor name="FL_calf" joint="FL_calf_joint" ctrlrange="-35.55 35.55"/>
    <motor name="FR_hip" joint="FR_hip_joint" ctrlrange="-23.7 23.7"/>
    <motor name="FR_thigh" joint="FR_thigh_joint" ctrlrange="-23.7 23.7"/>
    <motor name="FR_calf" joint="FR_calf_joint" ctrlrange="-35.55 35.55"/>
    <motor name="RL_hip" joint="RL_hip_joint" ctrlrange="-23.7 23.7"/>
    <motor name="RL_thigh" joint="RL_thigh_joint" ctrlrange="-23.7 23.7"/>
    <motor name="RL_calf" joint="RL_calf_joint" ctrlrange="-35.55 35.55"/>
    <motor name="RR_hip" joint="RR_hip_joint" ctrlrange="-23.7 23.7"/>
    <motor name="RR_thigh" joint="RR_thigh_joint" ctrlrange="-23.7 23.7"/>
    <motor name="RR_calf" joint="RR_calf_joint" ctrlrange="-35.55 35.55"/>
  </actuator>
</mujoco>
