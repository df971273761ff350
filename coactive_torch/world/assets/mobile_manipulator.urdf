<?xml version="1.0"?>
<!--
  coactive_torch mobile manipulator.
  A planar base (prismatic x, prismatic y, continuous yaw) carrying a mast and a
  5-joint arm (shoulder yaw, shoulder pitch, elbow pitch, wrist pitch, wrist roll)
  that ends in a parallel gripper. `gripper_frame` is the point between the finger
  tips: the point every reach, grasp and release is measured at.

  Conventions: x is the robot's forward direction, z is up, lengths in metres,
  angles in radians. A positive pitch rotation tips a link's +x axis downward.
  Masses are nominal: the robot is kinematic in every use of this project.
-->
<robot name="coactive_mobile_manipulator">
  <material name="base_grey"><color rgba="0.35 0.37 0.40 1"/></material>
  <material name="arm_white"><color rgba="0.90 0.90 0.88 1"/></material>
  <material name="accent"><color rgba="0.95 0.55 0.10 1"/></material>

  <link name="world">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="base_x_link">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="base_y_link">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="base_x" type="prismatic">
    <parent link="world"/><child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-50" upper="50" effort="100" velocity="1.0"/>
  </joint>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-50" upper="50" effort="100" velocity="1.0"/>
  </joint>
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100" velocity="1.5"/>
  </joint>

  <!-- Base: a 0.25 m radius drum, 0.30 m tall, its underside 0.02 m above the floor. -->
  <link name="base_link">
    <visual><origin xyz="0 0 0.17"/><geometry><cylinder radius="0.25" length="0.30"/></geometry><material name="base_grey"/></visual>
    <collision><origin xyz="0 0 0.17"/><geometry><cylinder radius="0.25" length="0.30"/></geometry></collision>
    <inertial><origin xyz="0 0 0.17"/><mass value="20"/><inertia ixx="0.5" iyy="0.5" izz="0.6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <!-- Mast from the top of the drum to the shoulder at 0.95 m. -->
  <joint name="mast_fixed" type="fixed">
    <parent link="base_link"/><child link="mast_link"/>
    <origin xyz="-0.05 0 0.32" rpy="0 0 0"/>
  </joint>
  <link name="mast_link">
    <visual><origin xyz="0 0 0.30"/><geometry><box size="0.10 0.10 0.60"/></geometry><material name="base_grey"/></visual>
    <collision><origin xyz="0 0 0.30"/><geometry><box size="0.10 0.10 0.60"/></geometry></collision>
    <inertial><origin xyz="0 0 0.30"/><mass value="3"/><inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="mast_link"/><child link="shoulder_link"/>
    <origin xyz="0.05 0 0.63" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="1.5"/>
  </joint>
  <link name="shoulder_link">
    <visual><geometry><sphere radius="0.06"/></geometry><material name="accent"/></visual>
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="50" velocity="1.5"/>
  </joint>
  <link name="upper_arm_link">
    <visual><origin xyz="0.20 0 0"/><geometry><box size="0.40 0.07 0.07"/></geometry><material name="arm_white"/></visual>
    <collision><origin xyz="0.20 0 0"/><geometry><box size="0.36 0.06 0.06"/></geometry></collision>
    <inertial><origin xyz="0.20 0 0"/><mass value="1.5"/><inertia ixx="0.001" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0.40 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="forearm_link">
    <visual><origin xyz="0.175 0 0"/><geometry><box size="0.35 0.06 0.06"/></geometry><material name="arm_white"/></visual>
    <collision><origin xyz="0.175 0 0"/><geometry><box size="0.31 0.05 0.05"/></geometry></collision>
    <inertial><origin xyz="0.175 0 0"/><mass value="1.0"/><inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="2.0"/>
  </joint>
  <link name="wrist_link">
    <visual><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.05 0.05"/></geometry><material name="accent"/></visual>
    <inertial><origin xyz="0.03 0 0"/><mass value="0.3"/><inertia ixx="0.0005" iyy="0.0005" izz="0.0005" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_link"/><child link="gripper_link"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="3.0"/>
  </joint>
  <link name="gripper_link">
    <visual><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.12 0.04"/></geometry><material name="base_grey"/></visual>
    <collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.10 0.04"/></geometry></collision>
    <inertial><origin xyz="0.02 0 0"/><mass value="0.3"/><inertia ixx="0.0005" iyy="0.0005" izz="0.0005" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <!-- Gripper frame: between the finger tips, 0.10 m ahead of the roll joint. -->
  <joint name="gripper_frame_fixed" type="fixed">
    <parent link="gripper_link"/><child link="gripper_frame"/>
    <origin xyz="0.10 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_frame">
    <inertial><mass value="0.001"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="finger_left" type="prismatic">
    <parent link="gripper_link"/><child link="finger_left_link"/>
    <origin xyz="0.07 0.005 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="10" velocity="0.2"/>
  </joint>
  <link name="finger_left_link">
    <visual><origin xyz="0 0.005 0"/><geometry><box size="0.06 0.01 0.03"/></geometry><material name="accent"/></visual>
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="finger_right" type="prismatic">
    <parent link="gripper_link"/><child link="finger_right_link"/>
    <origin xyz="0.07 -0.005 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="10" velocity="0.2"/>
  </joint>
  <link name="finger_right_link">
    <visual><origin xyz="0 -0.005 0"/><geometry><box size="0.06 0.01 0.03"/></geometry><material name="accent"/></visual>
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
