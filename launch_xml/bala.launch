<!-- bala.launch: the BALA pipeline against a real Baxter or any camera.
       camera -> frame_capture -> cnn_node -> lstm_node -> knowledge_node -> q_learner -> teacher
     Everything runs in namespace /bala. On a real Baxter the defaults are right; for another
     camera set image_topic (or remap it).

     Args:
       image_topic            camera image topic (sensor_msgs/Image)        (default /cameras/head_camera/image)
       teacher                who answers the robot's questions:            (default face)
                                face      Baxter's face screen + navigator buttons (real robot or stand-in)
                                console   a person at the terminal that runs roslaunch
                                simulated the stand-in's simulated cooperator (needs /standin/scene)
                                replay    answers recorded in a bag (replay.launch)
                                none      no teacher: the robot still learns from /bala/label
       memory_dir             folder of the learned memory (q_matrix.sqlite, knowledge.db);
                              empty = $ROS_HOME/bala (ROS_HOME defaults to ~/.ros)        (default "")
       model_dir              model set (manifest.json, cnn.pt, lstm.pt, ...); empty = $(find bala)/models (default "")
       device                 torch device of the CNN and LSTM: auto | cpu | cuda         (default auto)
       cnn_threads            CPU threads of cnn_node                                     (default 2)
       respawn                respawn the learning nodes if they die (memory is durable)  (default true)
       perception_machine     host that runs cnn_node and lstm_node, e.g. a GPU computer;
                              localhost = this computer (no ssh)                          (default localhost)
       perception_user        ssh user on perception_machine; empty = your own            (default "")
       perception_env_loader  env-loader script on perception_machine (sources its workspace)
                                                                  (default $(find bala)/tools/env_loader.sh)
       capture_manager        nodelet manager to load frame_capture into (for example the
                              camera driver's); empty = its own process                   (default "")
       frame_period           seconds between sampled frames (the paper: 0.1)             (default 0.1)
       output                 where the nodes log: screen, or log (their log files); the console
                              teacher is always on screen                                  (default screen)
-->
<launch>
  <arg name="image_topic" default="/cameras/head_camera/image"/>
  <arg name="teacher" default="face"/>
  <arg name="memory_dir" default=""/>
  <arg name="model_dir" default=""/>
  <arg name="device" default="auto"/>
  <arg name="cnn_threads" default="2"/>
  <arg name="respawn" default="true"/>
  <arg name="perception_machine" default="localhost"/>
  <arg name="perception_user" default=""/>
  <arg name="perception_env_loader" default="$(find bala)/tools/env_loader.sh"/>
  <arg name="capture_manager" default=""/>
  <arg name="frame_period" default="0.1"/>
  <arg name="output" default="screen"/>

  <machine if="$(eval perception_user == '')" name="perception" address="$(arg perception_machine)"
           env-loader="$(arg perception_env_loader)" default="false"/>
  <machine unless="$(eval perception_user == '')" name="perception" address="$(arg perception_machine)"
           user="$(arg perception_user)" env-loader="$(arg perception_env_loader)" default="false"/>

  <!-- frame capture: on the robot side, next to the camera -->
  <include file="$(find bala)/launch_xml/frame_capture.launch">
    <arg name="image_topic" value="$(arg image_topic)"/>
    <arg name="manager" value="$(arg capture_manager)"/>
    <arg name="period" value="$(arg frame_period)"/>
    <arg name="namespace" value="bala"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <group ns="bala">

    <!-- perception: may run on another computer (perception_machine) -->
    <node machine="perception" pkg="bala" type="cnn_node" name="cnn_node" output="$(arg output)" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find bala)/config/cnn_node.yaml"/>
      <param name="model_dir" value="$(arg model_dir)"/>
      <param name="device" value="$(arg device)"/>
      <param name="threads" value="$(arg cnn_threads)"/>
    </node>
    <node machine="perception" pkg="bala" type="lstm_node" name="lstm_node" output="$(arg output)" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find bala)/config/lstm_node.yaml"/>
      <param name="model_dir" value="$(arg model_dir)"/>
      <param name="device" value="$(arg device)"/>
    </node>

    <!-- cognition: knowledge graph and Q matrix, with the durable memory -->
    <node pkg="bala" type="knowledge_node" name="knowledge_node" output="$(arg output)" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find bala)/config/knowledge_node.yaml"/>
      <param if="$(eval memory_dir != '')" name="database" value="$(arg memory_dir)/knowledge.db"/>
      <param if="$(eval model_dir == '')" name="initial_graph" value="$(find bala)/models/knowledge.db"/>
      <param unless="$(eval model_dir == '')" name="initial_graph" value="$(arg model_dir)/knowledge.db"/>
    </node>
    <node pkg="bala" type="q_learner" name="q_learner" output="$(arg output)" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find bala)/config/q_learner.yaml"/>
      <param if="$(eval memory_dir != '')" name="database_path" value="$(arg memory_dir)/q_matrix.sqlite"/>
    </node>

    <!-- the teacher: serves /bala/ask_human -->
    <node if="$(eval teacher == 'face')" pkg="bala" type="baxter_face" name="baxter_face" output="$(arg output)">
      <rosparam command="load" file="$(find bala)/config/baxter_face.yaml"/>
    </node>
    <node if="$(eval teacher == 'console')" pkg="bala" type="console_teacher" name="console_teacher"
          output="screen" launch-prefix=""/>
    <node if="$(eval teacher == 'simulated')" pkg="bala" type="simulated_cooperator" name="simulated_cooperator"
          output="$(arg output)">
      <rosparam command="load" file="$(find bala)/config/simulated_cooperator.yaml"/>
    </node>
    <node if="$(eval teacher == 'replay')" pkg="bala" type="replay_teacher" name="replay_teacher" output="$(arg output)">
      <rosparam command="load" file="$(find bala)/config/replay_teacher.yaml"/>
    </node>
  </group>
</launch>
