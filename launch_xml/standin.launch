<!-- The Baxter stand-in: baxter_standin (Bullet world + renderer, Baxter SDK topics and
     services), robot_state_publisher (tf of the robot's links) and optionally rviz.
     It runs in the root namespace, as the Baxter SDK's names (/robot/..., /cameras/...)
     are absolute. Example: roslaunch bala standin.launch rviz:=true
-->
<launch>
  <!-- rviz: also start rviz with config/standin.rviz (robot, tf, head camera, face screen) -->
  <arg name="rviz" default="false"/>
  <!-- cameras: Baxter cameras to open at start, a YAML list (at most two) -->
  <arg name="cameras" default="[head_camera]"/>
  <!-- world: the world file (room, furniture, objects, lights, camera optics, noise) -->
  <arg name="world" default="$(find bala)/config/standin_world.yaml"/>
  <!-- urdf: the robot description, loaded as robot_description for the node, rviz and tf -->
  <arg name="urdf" default="$(find bala)/urdf/baxter_standin.urdf"/>
  <!-- seed: seed of image noise and world randomness; -1 keeps the world file's -->
  <arg name="seed" default="-1"/>
  <!-- start_enabled: start with the robot enabled (the real Baxter boots disabled) -->
  <arg name="start_enabled" default="true"/>
  <!-- chest_camera: publish the chest RGB-D camera on /camera/rgb and /camera/depth -->
  <arg name="chest_camera" default="true"/>
  <!-- observer: publish the observer view on /standin/observer/image -->
  <arg name="observer" default="true"/>
  <!-- config: the node's parameter file -->
  <arg name="config" default="$(find bala)/config/standin.yaml"/>

  <param name="robot_description" textfile="$(arg urdf)"/>

  <node pkg="bala" type="baxter_standin" name="baxter_standin" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="urdf_file" value="$(arg urdf)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="start_enabled" value="$(arg start_enabled)"/>
    <param name="chest_camera/enabled" value="$(arg chest_camera)"/>
    <param name="observer/enabled" value="$(arg observer)"/>
    <rosparam param="cameras" subst_value="true">$(arg cameras)</rosparam>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="robot/joint_states"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find bala)/config/standin.rviz"/>
</launch>
