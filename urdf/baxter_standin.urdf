<?xml version="1.0"?>
<!-- bala's Baxter stand-in, plain URDF (no xacro). Kinematics follow Baxter's: the link
     and joint names, joint origins, axes, position and velocity limits of Baxter SDK 1.2.0
     (see ARCHITECTURE.md); geometry is primitive (boxes, cylinders, spheres) so that the
     stand-in's Bullet world and renderer, and rviz, all read this one file.
     Frames: root "base" sits on the pedestal top (0.93 m above the floor in the world file).
     Cameras follow REP 103: head_camera, left_hand_camera and right_hand_camera are optical
     frames (z forward, x right, y down), as image header frame_ids. The chest RGB-D camera
     has the openni frames camera_link (x forward) / camera_rgb_optical_frame /
     camera_depth_optical_frame; depth is registered to RGB (both optical frames coincide).
     Material "face_screen" marks the face display: the stand-in shows /robot/xdisplay on it. -->
<robot name="baxter">
  <material name="baxter_red"><color rgba="0.62 0.07 0.07 1"/></material>
  <material name="baxter_dark"><color rgba="0.18 0.18 0.2 1"/></material>
  <material name="baxter_black"><color rgba="0.05 0.05 0.06 1"/></material>
  <material name="baxter_grey"><color rgba="0.62 0.63 0.65 1"/></material>
  <material name="face_screen"><color rgba="0.1 0.1 0.12 1"/></material>

  <!-- root: top of the pedestal -->
  <link name="base"/>
  <link name="torso">
    <visual>
      <origin xyz="-0.02 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.36 0.46 0.14"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="-0.04 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.25 0.30 0.50"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.085 0 0.40" rpy="0 0 0"/>
      <geometry><box size="0.04 0.26 0.30"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0.06 0 0.66" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.08"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.36 0.46 0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.04 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.25 0.30 0.50"/></geometry>
    </collision>
  </link>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- pedestal: column and wheeled foot down to the floor -->
  <link name="pedestal">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.16" length="0.04"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.46" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.84"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.87" rpy="0 0 0"/>
      <geometry><box size="0.62 0.56 0.06"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <visual>
      <origin xyz="0.27 0.24 -0.905" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0.27 -0.24 -0.905" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.27 0.24 -0.905" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="-0.27 -0.24 -0.905" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.46" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.84"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.89" rpy="0 0 0"/>
      <geometry><box size="0.62 0.56 0.08"/></geometry>
    </collision>
  </link>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- head: pans about z on the neck -->
  <link name="head">
    <visual>
      <origin xyz="0.03 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.10 0.12 0.10"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.10 0.12 0.10"/></geometry>
    </collision>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.686" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="10" velocity="1.5"/>
  </joint>
  <!-- screen: the face; frame as Baxter's: x to the robot's left, y up, z out of the screen -->
  <link name="screen">
    <visual>
      <origin xyz="0 -0.005 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.30 0.22 0.03"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <collision>
      <origin xyz="0 -0.005 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.30 0.22 0.03"/></geometry>
    </collision>
  </link>
  <joint name="head_nod" type="fixed">
    <parent link="head"/>
    <child link="screen"/>
    <origin xyz="0.1227 0 0" rpy="1.750568 0 1.570796"/>
  </joint>
  <!-- display: the 1024x600 face display surface (its +z face shows /robot/xdisplay) -->
  <link name="display">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><box size="0.218 0.128 0.002"/></geometry>
      <material name="face_screen"/>
    </visual>
  </link>
  <joint name="display_joint" type="fixed">
    <parent link="screen"/>
    <child link="display"/>
    <origin xyz="0 -0.005 0" rpy="0 0 0"/>
  </joint>
  <!-- head_camera: optical frame (REP 103), 21 degrees below the horizon -->
  <link name="head_camera">
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.03 0.02 0.02"/></geometry>
      <material name="baxter_black"/>
    </visual>
  </link>
  <joint name="head_camera" type="fixed">
    <parent link="head"/>
    <child link="head_camera"/>
    <origin xyz="0.12839 0 0.06368" rpy="-1.937297 0 -1.570796"/>
  </joint>
  <!-- chest RGB-D camera (Kinect style), x forward, 12 degrees down -->
  <link name="camera_link">
    <visual>
      <origin xyz="-0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.28 0.04"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <visual>
      <origin xyz="0.0 -0.03 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.012" length="0.005"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.0 0.03 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.012" length="0.005"/></geometry>
      <material name="baxter_dark"/>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="torso"/>
    <child link="camera_link"/>
    <origin xyz="0.14 0 0.47" rpy="0 0.20944 0"/>
  </joint>
  <link name="camera_rgb_frame"/>
  <joint name="camera_rgb_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_rgb_frame"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="camera_rgb_optical_frame"/>
  <joint name="camera_rgb_optical_joint" type="fixed">
    <parent link="camera_rgb_frame"/>
    <child link="camera_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="camera_depth_frame"/>
  <joint name="camera_depth_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_depth_frame"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="camera_depth_optical_frame"/>
  <joint name="camera_depth_optical_joint" type="fixed">
    <parent link="camera_depth_frame"/>
    <child link="camera_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>

  <!-- left arm -->
  <link name="left_arm_mount">
    <visual>
      <origin xyz="0.055 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.06"/></geometry>
      <material name="baxter_dark"/>
    </visual>
  </link>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <link name="left_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.25"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0.04 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.13 0.13 0.10"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.27"/></geometry>
    </collision>
  </link>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7017" upper="1.7017" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.055 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.11 0.11"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_upper_elbow">
    <visual>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.22"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0.035 0 0.24" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.08"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0542" upper="3.0542" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.10 0.10"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.5707963 -1.5707963 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
  </joint>
  <link name="left_upper_forearm">
    <visual>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>
  <link name="left_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.055 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.085 0.085"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.5707963 -1.5707963 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="15" velocity="4.0"/>
  </joint>
  <link name="left_wrist">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.10"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>
  <!-- left hand: electric gripper, fingers open -->
  <link name="left_hand">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.13 0.03"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <visual>
      <origin xyz="0 0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.13 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
    </collision>
  </link>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <!-- left_gripper: between the fingertips (the SDK's endpoint frame) -->
  <link name="left_gripper"/>
  <joint name="left_endpoint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_gripper"/>
    <origin xyz="0 0 0.125" rpy="0 0 0"/>
  </joint>
  <!-- left_hand_camera: optical frame (REP 103), looking along the gripper -->
  <link name="left_hand_camera">
    <visual>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.01"/></geometry>
      <material name="baxter_dark"/>
    </visual>
  </link>
  <joint name="left_hand_camera" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.5707963"/>
  </joint>

  <!-- right arm -->
  <link name="right_arm_mount">
    <visual>
      <origin xyz="0.055 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.06"/></geometry>
      <material name="baxter_dark"/>
    </visual>
  </link>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <link name="right_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.25"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0.04 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.13 0.13 0.10"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.27"/></geometry>
    </collision>
  </link>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7017" upper="1.7017" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.055 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.11 0.11"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_upper_elbow">
    <visual>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.22"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0.035 0 0.24" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.08"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0542" upper="3.0542" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.10 0.10"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.5707963 -1.5707963 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_upper_forearm">
    <visual>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>
  <link name="right_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <visual>
      <origin xyz="0.055 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 0.085 0.085"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.5707963 -1.5707963 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="15" velocity="4.0"/>
  </joint>
  <link name="right_wrist">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.10"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.10"/></geometry>
    </collision>
  </link>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.5707963 0 1.5707963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>
  <!-- right hand: electric gripper, fingers open -->
  <link name="right_hand">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.13 0.03"/></geometry>
      <material name="baxter_black"/>
    </visual>
    <visual>
      <origin xyz="0 0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.05 0.13 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.045 0.08" rpy="0 0 0"/>
      <geometry><box size="0.015 0.02 0.10"/></geometry>
    </collision>
  </link>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <!-- right_gripper: between the fingertips (the SDK's endpoint frame) -->
  <link name="right_gripper"/>
  <joint name="right_endpoint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.125" rpy="0 0 0"/>
  </joint>
  <!-- right_hand_camera: optical frame (REP 103), looking along the gripper -->
  <link name="right_hand_camera">
    <visual>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.01"/></geometry>
      <material name="baxter_dark"/>
    </visual>
  </link>
  <joint name="right_hand_camera" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.5707963"/>
  </joint>
</robot>
