<?xml version="1.0"?>
<!--
  UR5 (CB3, "serie 3") for shared-control: kinematics, limits, masses and centres of mass from
  Universal Robots' published parameters, as carried by Universal_Robots_ROS2_Description
  (config/ur5/*.yaml, BSD-3-Clause, Copyright (c) Universal Robots A/S). Link frames follow that
  description: `base` is the UR controller's Base frame (what the teach pendant and RTDE
  actual_TCP_pose report), base_link is REP-103 aligned (Rz(pi) from `base`), `tool0` is the flange
  with a zero TCP offset. Standard DH: d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915,
  d5 0.09465, d6 0.0823.

  Collision geometry is primitive and drawn by hand around the real arm: one cylinder per joint
  housing, about its joint axis (radii 0.060 shoulder/elbow, 0.045 wrists), and one per tube
  (upper arm r 0.054, forearm r 0.040), the radii UR's description lists as measured. Every
  distance the control loop computes uses these primitives (and the sphere covers). The visual
  geometry is the UR5's own meshes, meshes/ur5/*.glb: ros-industrial's ur_description (BSD), by
  way of PyPI's example-robot-data 6.0.0; see meshes/ur5/PROVENANCE.md. Their origins are
  meshes/ur5/visuals.toml's (tools/ur5_meshes.py computes them from both descriptions).

  Limits: +-2pi on every joint but the elbow (+-pi, as the ROS description restricts it), 3.14 rad/s,
  and 12 rad/s^2 joint acceleration (URDF 1.2 attribute; UR publishes no acceleration limit, 12 is
  the value cuRobo plans UR5e motions with).

  BSD 3-Clause License. Redistribution and use in source and binary forms, with or without
  modification, are permitted provided that the following conditions are met: (1) redistributions
  of source code must retain the above copyright notice, this list of conditions and the following
  disclaimer; (2) redistributions in binary form must reproduce the above copyright notice, this
  list of conditions and the following disclaimer in the documentation and/or other materials
  provided with the distribution; (3) neither the name of the copyright holder nor the names of its
  contributors may be used to endorse or promote products derived from this software without
  specific prior written permission. THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND
  CONTRIBUTORS "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
  IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO
  EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL,
  SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE.
-->
<robot name="ur5">
  <material name="ur_joint"><color rgba="0.42 0.55 0.66 1"/></material>
  <material name="ur_tube"><color rgba="0.82 0.83 0.85 1"/></material>
  <material name="ur_dark"><color rgba="0.22 0.24 0.27 1"/></material>
  <link name="base_link">
  </link>
  <link name="base_link_inertia">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.004433333333333333" ixy="0" ixz="0" iyy="0.004433333333333333" iyz="0" izz="0.0072"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 -3.141592653589793"/><geometry><mesh filename="meshes/ur5/base.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0.043" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.086"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <inertial><origin xyz="0 -0.00193 -0.02561" rpy="0 0 0"/><mass value="3.7"/><inertia ixx="0.014972358333333331" ixy="0" ixz="0" iyy="0.014972358333333331" iyz="0" izz="0.01040625"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 -3.141592653589793"/><geometry><mesh filename="meshes/ur5/shoulder.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <inertial><origin xyz="-0.2125 0 0.11336" rpy="0 1.5707963267948966 0"/><mass value="8.393"/><inertia ixx="0.13388583541666665" ixy="0" ixz="0" iyy="0.13388583541666665" iyz="0" izz="0.0151074"/></inertial>
    <visual><origin xyz="0 0 0.13585" rpy="1.5707963267948966 0 -1.5707963267948966"/><geometry><mesh filename="meshes/ur5/upperarm.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0.1275" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.135"/></geometry></collision>
    <collision><origin xyz="-0.2125 0 0.13585" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.054" length="0.425"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <inertial><origin xyz="-0.24225 0 0.0265" rpy="0 1.5707963267948966 0"/><mass value="2.33"/><inertia ixx="0.031216803515624995" ixy="0" ixz="0" iyy="0.031216803515624995" iyz="0" izz="0.004095"/></inertial>
    <visual><origin xyz="0 0 0.01615" rpy="1.5707963267948966 0 -1.5707963267948966"/><geometry><mesh filename="meshes/ur5/forearm.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0.0775" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.225"/></geometry></collision>
    <collision><origin xyz="-0.196125 0 0.01615" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.39225"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <inertial><origin xyz="0 -0.01634 -0.0018" rpy="0 0 0"/><mass value="1.219"/><inertia ixx="0.002013889583333333" ixy="0" ixz="0" iyy="0.002013889583333333" iyz="0" izz="0.0021942"/></inertial>
    <visual><origin xyz="0 0 -0.093" rpy="1.5707963267948966 0 0"/><geometry><mesh filename="meshes/ur5/wrist1.glb"/></geometry></visual>
    <collision><origin xyz="0 0 -0.045" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.18"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <inertial><origin xyz="0 0.01634 -0.0018" rpy="0 0 0"/><mass value="1.219"/><inertia ixx="0.0018310395833333333" ixy="0" ixz="0" iyy="0.0018310395833333333" iyz="0" izz="0.0021942"/></inertial>
    <visual><origin xyz="0 0 -0.09465" rpy="0 0 0"/><geometry><mesh filename="meshes/ur5/wrist2.glb"/></geometry></visual>
    <collision><origin xyz="0 0 -0.0475" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.185"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <inertial><origin xyz="0 0 -0.001159" rpy="0 0 0"/><mass value="0.1879"/><inertia ixx="8.062475833333332e-05" ixy="0" ixz="0" iyy="8.062475833333332e-05" iyz="0" izz="0.0001321171875"/></inertial>
    <visual><origin xyz="0 0 -0.0823" rpy="1.5707963267948966 0 0"/><geometry><mesh filename="meshes/ur5/wrist3.glb"/></geometry></visual>
    <collision><origin xyz="0 0 -0.06365" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1273"/></geometry></collision>
  </link>
  <link name="flange">
  </link>
  <link name="tool0">
  </link>
  <link name="base">
  </link>
  <joint name="base_link-base_link_inertia" type="fixed"><parent link="base_link"/><child link="base_link_inertia"/><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/></joint>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base_link_inertia"/><child link="shoulder_link"/><origin xyz="0 0 0.089159" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="shoulder_lift_joint" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="elbow_joint" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="wrist_1_joint" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/><origin xyz="-0.39225 0 0.10915" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="wrist_2_joint" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/><origin xyz="0 -0.09465 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="wrist_3_joint" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/><origin xyz="0 0.0823 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/><axis xyz="0 0 1"/><limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14" acceleration="12.0"/></joint>
  <joint name="wrist_3-flange" type="fixed"><parent link="wrist_3_link"/><child link="flange"/><origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/></joint>
  <joint name="flange-tool0" type="fixed"><parent link="flange"/><child link="tool0"/><origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/></joint>
  <joint name="base_link-base_fixed_joint" type="fixed"><parent link="base_link"/><child link="base"/><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/></joint>
</robot>
