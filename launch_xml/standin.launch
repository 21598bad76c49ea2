<!-- The Baxter stand-in: baxter_standin (Bullet world + renderer, Baxter SDK topics and
     services), robot_state_publisher (tf of the robot's links) and optionally rviz.
     It runs in the root namespace, as the Baxter SDK's names (/robot/..., /cameras/...)
     are absolute. Example: roslaunch bala standin.launch rviz:=true
     The person performs scenes: roslaunch bala standin.launch schedule:=list
       schedule_scenes:="[wipe_table, open_door]" (or schedule:=repeat schedule_scenes:="[wave_hand]",
       schedule:=random schedule_seed:=7); /standin/set_scene and /standin/demonstrate switch it.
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
  <!-- person: a person performs scenes in the room (ground truth on /standin/scene, skeleton on tf) -->
  <arg name="person" default="true"/>
  <!-- schedule: order of the person's scenes: random, list (schedule_scenes in order, cycling) or
       repeat (the one scene of schedule_scenes) -->
  <arg name="schedule" default="random"/>
  <!-- schedule_scenes: YAML list of scene names (config/scenes.yaml); random: the pool, [] = all -->
  <arg name="schedule_scenes" default="[]"/>
  <!-- schedule_seed: seed of the random order and of the person's appearance (same seed, same stream) -->
  <arg name="schedule_seed" default="0"/>
  <!-- scenes: the scene file -->
  <arg name="scenes" default="$(find bala)/config/scenes.yaml"/>
  <!-- variations: randomisation ranges of the performances (the offline exporter's file too) -->
  <arg name="variations" default="$(find bala)/config/variations.yaml"/>
  <!-- world_variation: the room's and the head camera's look: stream (one variation for the whole
       stream, from schedule_seed), performance (each performance its seed's, as the exported clip
       of that seed: a scene-boundary cue a real camera does not give, only to measure it) or none
       (the world file's look throughout) -->
  <arg name="world_variation" default="stream"/>
  <!-- output: where the stand-in logs: screen, or log (its log file) -->
  <arg name="output" default="screen"/>

  <param name="robot_description" textfile="$(arg urdf)"/>

  <node pkg="bala" type="baxter_standin" name="baxter_standin" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="world_file" value="$(arg world)"/>
    <param name="urdf_file" value="$(arg urdf)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="start_enabled" value="$(arg start_enabled)"/>
    <param name="chest_camera/enabled" value="$(arg chest_camera)"/>
    <param name="observer/enabled" value="$(arg observer)"/>
    <rosparam param="cameras" subst_value="true">$(arg cameras)</rosparam>
    <param name="person/enabled" value="$(arg person)"/>
    <param name="person/scenes_file" value="$(arg scenes)"/>
    <param name="variations_file" value="$(arg variations)"/>
    <param name="person/world_variation" type="str" value="$(arg world_variation)"/>
    <param name="person/schedule/mode" value="$(arg schedule)"/>
    <param name="person/schedule/seed" value="$(arg schedule_seed)"/>
    <rosparam param="person/schedule/scenes" subst_value="true">$(arg schedule_scenes)</rosparam>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="robot/joint_states"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find bala)/config/standin.rviz"/>
</launch>
