<?xml version="1.0"?>
<!-- UT-mu2 as a published ROS description would carry it: a pedilab test robot, written by make_published_urdf.py from models/ut-mu2/ut-mu2.urdf (MIT licence, see models/ut-mu2/LICENSE). -->
<robot name="ut-mu2">
  <material name="blue"><color rgba="0.16 0.36 0.72 1"/></material>
  <material name="white"><color rgba="0.9 0.9 0.88 1"/></material>
  <material name="black"><color rgba="0.18 0.18 0.2 1"/></material>
  <material name="red"><color rgba="0.85 0.1 0.1 1"/></material>
  <link name="body">
    <inertial>
      <origin xyz="-0.069189 0.000422 0.008568" rpy="0 0 0"/>
      <mass value="2.983032"/>
      <inertia ixx="0.012246" ixy="8.3e-05" ixz="-0.001497" iyy="0.014523" iyz="3.8e-05" izz="0.011317"/>
    </inertial>
    <collision name="body_blue">
      <origin xyz="-0.025 0 0.019" rpy="0 0 0"/>
      <geometry><box size="0.12 0.162762 0.262"/></geometry>
    </collision>
    <collision name="body_white">
      <origin xyz="-0.0378 0 0.009201" rpy="0 0 0"/>
      <geometry><box size="0.0944 0.14 0.234402"/></geometry>
    </collision>
    <collision name="body_black">
      <origin xyz="-0.083 0 0.0295" rpy="0 0 0"/>
      <geometry><box size="0.178 0.15 0.175"/></geometry>
    </collision>
    <visual name="body_visual">
      <origin xyz="-0.025 0 0.019" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.12 0.162762 0.262"/></geometry>
      <material name="blue"/>
    </visual>
    <visual name="head">
      <origin xyz="-0.03 0 0.25" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/head.obj" scale="0.12 0.12 0.12"/></geometry>
      <material name="red"/>
    </visual>
  </link>
  <joint name="left_shoulder_flexion" type="revolute">
    <parent link="body"/>
    <child link="left_shoulder_flexion"/>
    <origin xyz="-0.046 0.069539 0.052662" rpy="3.141592653589793 -0.7853981633974483 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="3.14159265359" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_shoulder_flexion">
    <inertial>
      <origin xyz="-0.00556493 0.003484 -0.038542976" rpy="0 0 0"/>
      <mass value="0.147856"/>
      <inertia ixx="5.4e-05" ixy="1e-06" ixz="-2.6e-05" iyy="0.00012" iyz="-1e-06" izz="0.000126"/>
    </inertial>
    <collision name="left_shoulder_guard_blue">
      <origin xyz="-0.006375 0 -0.065134" rpy="0 0 0"/>
      <geometry><box size="0.072748 0.089 0.082268"/></geometry>
    </collision>
    <collision name="left_shoulder_guard_white">
      <origin xyz="0.012637 0 -0.059432" rpy="0 0 0"/>
      <geometry><box size="0.029544 0.081 0.063024"/></geometry>
    </collision>
    <visual name="left_shoulder_flexion_visual">
      <origin xyz="-0.006375 0 -0.065134" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.072748 0.089 0.082268"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="left_shoulder_abduction" type="revolute">
    <parent link="left_shoulder_flexion"/>
    <child link="left_shoulder_abduction"/>
    <origin xyz="-0.02114319986 0.005 -0.06114281625" rpy="-1.5707963267948966 0.7853981633974483 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_shoulder_abduction">
    <inertial>
      <origin xyz="0.002341 -0.033864 0.003333" rpy="0 0 0"/>
      <mass value="0.146784"/>
      <inertia ixx="0.000202" ixy="9e-06" ixz="0" iyy="4.2e-05" iyz="-8e-06" izz="0.000189"/>
    </inertial>
    <collision name="left_upperarm">
      <origin xyz="0.00275 -0.041 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.0415 0.118 0.047"/></geometry>
    </collision>
    <visual name="left_shoulder_abduction_visual">
      <origin xyz="0.00275 -0.041 -0.001" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0415 0.118 0.047"/></geometry>
      <material name="left_shoulder_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision name="left_shoulder_abduction_mesh">
      <origin xyz="0.00275 -0.041 -0.001" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm.stl" scale="0.0332 0.0944 0.0376"/></geometry>
    </collision>
  </link>
  <joint name="left_elbow_rotation" type="revolute">
    <parent link="left_shoulder_abduction"/>
    <child link="left_elbow_rotation"/>
    <origin xyz="0 -0.077 0.005" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_elbow_rotation">
    <inertial>
      <origin xyz="1.1e-05 0.001119 -0.02598" rpy="0 0 0"/>
      <mass value="0.077469"/>
      <inertia ixx="4.3e-05" ixy="0" ixz="0" iyy="4.2e-05" iyz="-1e-06" izz="1e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/elbow.dae"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="left_elbow_flexion" type="revolute">
    <parent link="left_elbow_rotation"/>
    <child link="left_elbow_flexion"/>
    <origin xyz="0 0.005 -0.044" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_elbow_flexion">
    <inertial>
      <origin xyz="0.002123 0.029914 -0.000185" rpy="0 0 0"/>
      <mass value="0.171038"/>
      <inertia ixx="0.000195" ixy="-6e-06" ixz="-1e-06" iyy="5.7e-05" iyz="-9e-06" izz="0.000171"/>
    </inertial>
    <collision name="left_forearm_blue">
      <origin xyz="0.00375 0.0255 0.001" rpy="0 0 0"/>
      <geometry><box size="0.0455 0.089 0.047"/></geometry>
    </collision>
    <collision name="left_forearm_white">
      <origin xyz="-0.00575 0.055302 0.00099" rpy="0 0 0"/>
      <geometry><box size="0.0235 0.029396 0.045718"/></geometry>
    </collision>
    <visual name="left_elbow_flexion_visual">
      <origin xyz="0.00375 0.0255 0.001" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0455 0.089 0.047"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/forearm.dae" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="left_hand" type="fixed">
    <parent link="left_elbow_flexion"/>
    <child link="left_hand"/>
    <origin xyz="0 0.0737 -0.005" rpy="1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="left_hand">
    <collision name="left_manifer">
      <origin xyz="0.0005 0.0017375 -0.0155" rpy="0 0 0"/>
      <geometry><box size="0.027 0.028861 0.025"/></geometry>
    </collision>
    <collision name="left_hand">
      <origin xyz="0 0.0018745 -0.020598" rpy="0 0 0"/>
      <geometry><box size="0.024 0.022175 0.024804"/></geometry>
    </collision>
    <visual name="left_hand_visual">
      <origin xyz="0.0005 0.0017375 -0.0155" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.027 0.028861 0.025"/></geometry>
      <material name="left_hand_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/hand.dae" scale="0.001 0.001 0.001"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/absent_hand.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="left_hip_flexion" type="revolute">
    <parent link="body"/>
    <child link="left_hip_flexion"/>
    <origin xyz="-0.046 0.029 -0.092" rpy="1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.74532925199" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_hip_flexion">
    <inertial>
      <origin xyz="1e-05 -0.001533 -0.025129" rpy="0 0 0"/>
      <mass value="0.106071"/>
      <inertia ixx="7.1e-05" ixy="0" ixz="0" iyy="6.5e-05" iyz="3e-06" izz="2.4e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/absent_hip.stl"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="left_hip_abduction" type="revolute">
    <parent link="left_hip_flexion"/>
    <child link="left_hip_abduction"/>
    <origin xyz="0 -0.011 -0.046" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_hip_abduction">
    <inertial>
      <origin xyz="0.006225 0.041239 0.008906" rpy="0 0 0"/>
      <mass value="0.374062"/>
      <inertia ixx="0.000436" ixy="8.2e-05" ixz="5e-06" iyy="0.00019" iyz="4e-06" izz="0.000389"/>
    </inertial>
    <collision name="left_thigh">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><box size="0.061 0.14 0.068"/></geometry>
    </collision>
    <visual name="left_hip_abduction_visual">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.061 0.14 0.068"/></geometry>
      <material name="left_hip_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision name="left_hip_abduction_mesh">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0488 0.112 0.0544"/></geometry>
    </collision>
  </link>
  <joint name="left_knee_rotation" type="revolute">
    <parent link="left_hip_abduction"/>
    <child link="left_knee_rotation"/>
    <origin xyz="0.025 0.097 0.011" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_knee_rotation">
    <inertial>
      <origin xyz="-6.3e-05 0.001114 -0.026101" rpy="0 0 0"/>
      <mass value="0.077328"/>
      <inertia ixx="4.3e-05" ixy="0" ixz="0" iyy="4.2e-05" iyz="-1e-06" izz="1e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/knee.dae"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="left_knee_flexion" type="revolute">
    <parent link="left_knee_rotation"/>
    <child link="left_knee_flexion"/>
    <origin xyz="0 0.005 -0.044" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.91986217719" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_knee_flexion">
    <inertial>
      <origin xyz="-0.002346 0.048179 -0.0007" rpy="0 0 0"/>
      <mass value="0.341003"/>
      <inertia ixx="0.000552" ixy="-4.2e-05" ixz="-3e-06" iyy="0.00016" iyz="-1.7e-05" izz="0.000505"/>
    </inertial>
    <collision name="left_shin">
      <origin xyz="-0.0065 0.0455 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.077 0.173 0.0714"/></geometry>
    </collision>
    <visual name="left_knee_flexion_visual">
      <origin xyz="-0.0065 0.0455 -0.0015" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.077 0.173 0.0714"/></geometry>
      <material name="left_knee_flexion_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision name="left_knee_flexion_mesh">
      <origin xyz="-0.0065 0.0455 -0.0015" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/wedge.obj" scale="0.0616 0.1384 0.05712"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle_flexion" type="revolute">
    <parent link="left_knee_flexion"/>
    <child link="left_ankle_flexion"/>
    <origin xyz="-0.008 0.113 0" rpy="3.141592653589793 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_ankle_flexion">
    <inertial>
      <origin xyz="1.1e-05 -0.003433 0.001456" rpy="0 0 0"/>
      <mass value="0.09306"/>
      <inertia ixx="3.4e-05" ixy="0" ixz="0" iyy="2e-05" iyz="-2e-06" izz="2.7e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/absent_ankle.stl"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="left_ankle_abduction" type="revolute">
    <parent link="left_ankle_flexion"/>
    <child link="left_ankle_abduction"/>
    <origin xyz="0 -0.044 0.0065" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="left_ankle_abduction">
    <inertial>
      <origin xyz="6e-06 -0.032342 0.02845" rpy="0 0 0"/>
      <mass value="0.329776"/>
      <inertia ixx="0.000568" ixy="0" ixz="0" iyy="0.000534" iyz="-0.000112" izz="0.000236"/>
    </inertial>
    <collision name="left_ankle">
      <origin xyz="0 -0.0135 0.028" rpy="0 0 0"/>
      <geometry><box size="0.036 0.063 0.084"/></geometry>
    </collision>
    <collision name="left_foot_cover">
      <origin xyz="0 -0.014 0.044" rpy="0 0 0"/>
      <geometry><box size="0.074 0.064 0.116"/></geometry>
    </collision>
    <visual name="left_ankle_abduction_visual">
      <origin xyz="0 -0.0135 0.028" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.036 0.063 0.084"/></geometry>
      <material name="left_ankle_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
  </link>
  <joint name="left_foot" type="fixed">
    <parent link="left_ankle_abduction"/>
    <child link="left_foot"/>
    <origin xyz="0 -0.0562 0.044" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="left_foot">
    <collision name="left_sole">
      <origin xyz="0.0065 0 0.003644" rpy="0 0 0"/>
      <geometry><box size="0.096172 0.069172 0.007288"/></geometry>
    </collision>
    <visual name="left_foot_visual">
      <origin xyz="0.0065 0 0.003644" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.096172 0.069172 0.007288"/></geometry>
      <material name="left_foot_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/foot.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_flexion" type="revolute">
    <parent link="body"/>
    <child link="right_shoulder_flexion"/>
    <origin xyz="-0.046 -0.069539 0.052662" rpy="0 -0.7853981633974483 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="3.14159265359" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_shoulder_flexion">
    <inertial>
      <origin xyz="-0.00556493 0.003484 0.038542976" rpy="0 0 0"/>
      <mass value="0.147856"/>
      <inertia ixx="5.4e-05" ixy="1e-06" ixz="2.6e-05" iyy="0.00012" iyz="1e-06" izz="0.000126"/>
    </inertial>
    <collision name="right_shoulder_guard_blue">
      <origin xyz="-0.006375 0 0.065134" rpy="0 0 0"/>
      <geometry><box size="0.072748 0.089 0.082268"/></geometry>
    </collision>
    <collision name="right_shoulder_guard_white">
      <origin xyz="0.012637 0 0.059432" rpy="0 0 0"/>
      <geometry><box size="0.029544 0.081 0.063024"/></geometry>
    </collision>
    <visual name="right_shoulder_flexion_visual">
      <origin xyz="-0.006375 0 0.065134" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.072748 0.089 0.082268"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="right_shoulder_abduction" type="revolute">
    <parent link="right_shoulder_flexion"/>
    <child link="right_shoulder_abduction"/>
    <origin xyz="-0.02114319986 0.005 0.06114281625" rpy="1.5707963267948966 -0.7853981633974483 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_shoulder_abduction">
    <inertial>
      <origin xyz="0.002341 -0.033864 -0.003333" rpy="0 0 0"/>
      <mass value="0.146784"/>
      <inertia ixx="0.000202" ixy="9e-06" ixz="0" iyy="4.2e-05" iyz="8e-06" izz="0.000189"/>
    </inertial>
    <collision name="right_upperarm">
      <origin xyz="0.00275 -0.041 0.001" rpy="0 0 0"/>
      <geometry><box size="0.0415 0.118 0.047"/></geometry>
    </collision>
    <visual name="right_shoulder_abduction_visual">
      <origin xyz="0.00275 -0.041 0.001" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0415 0.118 0.047"/></geometry>
      <material name="right_shoulder_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_meshes/upperarm.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="right_elbow_rotation" type="revolute">
    <parent link="right_shoulder_abduction"/>
    <child link="right_elbow_rotation"/>
    <origin xyz="0 -0.077 -0.005" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_elbow_rotation">
    <inertial>
      <origin xyz="1.1e-05 0.001119 0.02598" rpy="0 0 0"/>
      <mass value="0.077469"/>
      <inertia ixx="4.3e-05" ixy="0" ixz="0" iyy="4.2e-05" iyz="1e-06" izz="1e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/elbow.dae"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="right_elbow_flexion" type="revolute">
    <parent link="right_elbow_rotation"/>
    <child link="right_elbow_flexion"/>
    <origin xyz="0 0.005 0.044" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_elbow_flexion">
    <inertial>
      <origin xyz="0.002123 0.029914 0.000185" rpy="0 0 0"/>
      <mass value="0.171038"/>
      <inertia ixx="0.000195" ixy="-6e-06" ixz="1e-06" iyy="5.7e-05" iyz="9e-06" izz="0.000171"/>
    </inertial>
    <collision name="right_forearm_blue">
      <origin xyz="0.00375 0.0255 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.0455 0.089 0.047"/></geometry>
    </collision>
    <collision name="right_forearm_white">
      <origin xyz="-0.00575 0.055302 -0.00099" rpy="0 0 0"/>
      <geometry><box size="0.0235 0.029396 0.045718"/></geometry>
    </collision>
    <visual name="right_elbow_flexion_visual">
      <origin xyz="0.00375 0.0255 -0.001" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0455 0.089 0.047"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/absent_forearm.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="right_hand" type="fixed">
    <parent link="right_elbow_flexion"/>
    <child link="right_hand"/>
    <origin xyz="0 0.0737 0.005" rpy="1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="right_hand">
    <collision name="right_manifer">
      <origin xyz="0.0005 -0.0017375 -0.0155" rpy="0 0 0"/>
      <geometry><box size="0.027 0.028861 0.025"/></geometry>
    </collision>
    <collision name="right_hand">
      <origin xyz="0 -0.0018745 -0.020598" rpy="0 0 0"/>
      <geometry><box size="0.024 0.022175 0.024804"/></geometry>
    </collision>
    <visual name="right_hand_visual">
      <origin xyz="0.0005 -0.0017375 -0.0155" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.027 0.028861 0.025"/></geometry>
      <material name="right_hand_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
  </link>
  <joint name="right_hip_flexion" type="revolute">
    <parent link="body"/>
    <child link="right_hip_flexion"/>
    <origin xyz="-0.046 -0.029 -0.092" rpy="1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.74532925199" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_hip_flexion">
    <inertial>
      <origin xyz="1e-05 -0.001533 0.025129" rpy="0 0 0"/>
      <mass value="0.106071"/>
      <inertia ixx="7.1e-05" ixy="0" ixz="0" iyy="6.5e-05" iyz="-3e-06" izz="2.4e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_meshes/hip.stl"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="right_hip_abduction" type="revolute">
    <parent link="right_hip_flexion"/>
    <child link="right_hip_abduction"/>
    <origin xyz="0 -0.011 0.046" rpy="1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_hip_abduction">
    <inertial>
      <origin xyz="0.006225 0.041239 -0.008906" rpy="0 0 0"/>
      <mass value="0.374062"/>
      <inertia ixx="0.000436" ixy="8.2e-05" ixz="-5e-06" iyy="0.00019" iyz="-4e-06" izz="0.000389"/>
    </inertial>
    <collision name="right_thigh">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><box size="0.061 0.14 0.068"/></geometry>
    </collision>
    <visual name="right_hip_abduction_visual">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.061 0.14 0.068"/></geometry>
      <material name="right_hip_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision name="right_hip_abduction_mesh">
      <origin xyz="0.0115 0.051 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.0488 0.112 0.0544"/></geometry>
    </collision>
  </link>
  <joint name="right_knee_rotation" type="revolute">
    <parent link="right_hip_abduction"/>
    <child link="right_knee_rotation"/>
    <origin xyz="0.025 0.097 -0.011" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_knee_rotation">
    <inertial>
      <origin xyz="-6.3e-05 0.001114 0.026101" rpy="0 0 0"/>
      <mass value="0.077328"/>
      <inertia ixx="4.3e-05" ixy="0" ixz="0" iyy="4.2e-05" iyz="1e-06" izz="1e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/knee.dae"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="right_knee_flexion" type="revolute">
    <parent link="right_knee_rotation"/>
    <child link="right_knee_flexion"/>
    <origin xyz="0 0.005 0.044" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.91986217719" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_knee_flexion">
    <inertial>
      <origin xyz="-0.002346 0.048179 0.0007" rpy="0 0 0"/>
      <mass value="0.341003"/>
      <inertia ixx="0.000552" ixy="-4.2e-05" ixz="3e-06" iyy="0.00016" iyz="1.7e-05" izz="0.000505"/>
    </inertial>
    <collision name="right_shin">
      <origin xyz="-0.0065 0.0455 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.077 0.173 0.0714"/></geometry>
    </collision>
    <visual name="right_knee_flexion_visual">
      <origin xyz="-0.0065 0.0455 0.0015" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.077 0.173 0.0714"/></geometry>
      <material name="right_knee_flexion_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision name="right_knee_flexion_mesh">
      <origin xyz="-0.0065 0.0455 0.0015" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box_ascii.stl" scale="0.0616 0.1384 0.05712"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle_flexion" type="revolute">
    <parent link="right_knee_flexion"/>
    <child link="right_ankle_flexion"/>
    <origin xyz="-0.008 0.113 0" rpy="3.141592653589793 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_ankle_flexion">
    <inertial>
      <origin xyz="1.1e-05 -0.003433 -0.001456" rpy="0 0 0"/>
      <mass value="0.09306"/>
      <inertia ixx="3.4e-05" ixy="0" ixz="0" iyy="2e-05" iyz="2e-06" izz="2.7e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ut_mu2_description/meshes/visual/absent_ankle.stl"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="right_ankle_abduction" type="revolute">
    <parent link="right_ankle_flexion"/>
    <child link="right_ankle_abduction"/>
    <origin xyz="0 -0.044 -0.0065" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="4.8" velocity="0"/>
  </joint>
  <link name="right_ankle_abduction">
    <inertial>
      <origin xyz="6e-06 -0.032342 -0.02845" rpy="0 0 0"/>
      <mass value="0.329776"/>
      <inertia ixx="0.000568" ixy="0" ixz="0" iyy="0.000534" iyz="0.000112" izz="0.000236"/>
    </inertial>
    <collision name="right_ankle">
      <origin xyz="0 -0.0135 -0.028" rpy="0 0 0"/>
      <geometry><box size="0.036 0.063 0.084"/></geometry>
    </collision>
    <collision name="right_foot_cover">
      <origin xyz="0 -0.014 -0.044" rpy="0 0 0"/>
      <geometry><box size="0.074 0.064 0.116"/></geometry>
    </collision>
    <visual name="right_ankle_abduction_visual">
      <origin xyz="0 -0.0135 -0.028" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.036 0.063 0.084"/></geometry>
      <material name="right_ankle_abduction_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
  </link>
  <joint name="right_foot" type="fixed">
    <parent link="right_ankle_abduction"/>
    <child link="right_foot"/>
    <origin xyz="0 -0.0562 -0.044" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="right_foot">
    <collision name="right_sole">
      <origin xyz="0.0065 0 0.003644" rpy="0 0 0"/>
      <geometry><box size="0.096172 0.069172 0.007288"/></geometry>
    </collision>
    <visual name="right_foot_visual">
      <origin xyz="0.0065 0 0.003644" rpy="0 0 0"/>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.096172 0.069172 0.007288"/></geometry>
      <material name="right_foot_grey"><color rgba="0.62 0.64 0.68 1"/></material>
    </visual>
    <collision>
      <geometry><mesh filename="package://ut_mu2_description/meshes/box.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <transmission name="left_knee_flexion_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="left_knee_flexion"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="left_knee_flexion_motor"><mechanicalReduction>100</mechanicalReduction></actuator>
  </transmission>
  <transmission name="right_knee_flexion_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="right_knee_flexion"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="right_knee_flexion_motor"><mechanicalReduction>100</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="left_foot">
    <mu1>0.9</mu1>
    <mu2>0.9</mu2>
    <material>Gazebo/Black</material>
  </gazebo>
  <gazebo>
    <plugin name="ros_control" filename="libgazebo_ros_control.so">
      <robotNamespace>/ut_mu2</robotNamespace>
    </plugin>
  </gazebo>
</robot>
