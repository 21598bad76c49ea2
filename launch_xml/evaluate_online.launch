<!-- evaluate_online.launch: the offline evaluation's 4-scene protocol live through ROS
     (make eval-online). The stand-in performs the exported corpora's clips (same scenes and
     seeds), the whole pipeline learns from an empty memory with the simulated cooperator, and
     online_evaluation (bala.evaluation.online) runs the protocol and writes its result file;
     the launch ends with it.
     Args:
       interactive  interactive corpus folder (its index.json gives scenes and seeds)  (required; "" = refuse)
       test         test corpus folder                                                 (required; "" = refuse)
       offline      offline eval.json to compare with; "" = none                       (default "")
       out          result file                                          (default results/eval_online.json)
       memory_dir   fresh folder for the run's learned memory           (default $(optenv ROS_HOME /tmp)/bala_online)
       model_dir    model set; empty = the package's models/                           (default "")
       order_index  which of the offline cross-validation orders to replay             (default 0)
       orders       the offline evaluation's number of orders (with seed: its orders)  (default 5)
       seed         the offline evaluation's seed                                      (default 0)
       test_clips   test clips per scene; 0 = all                                      (default 0)
-->
<launch>
  <arg name="interactive" default=""/>
  <arg name="test" default=""/>
  <arg name="offline" default=""/>
  <arg name="out" default="results/eval_online.json"/>
  <arg name="memory_dir" default="$(optenv ROS_HOME /tmp)/bala_online"/>
  <arg name="model_dir" default=""/>
  <arg name="order_index" default="0"/>
  <arg name="orders" default="5"/>
  <arg name="seed" default="0"/>
  <arg name="test_clips" default="0"/>

  <include file="$(find bala)/launch_xml/standin.launch">
    <arg name="rviz" value="false"/>
  </include>

  <include file="$(find bala)/launch_xml/bala.launch">
    <arg name="teacher" value="simulated"/>
    <arg name="memory_dir" value="$(arg memory_dir)"/>
    <arg name="model_dir" value="$(arg model_dir)"/>
  </include>

  <group ns="bala">
    <node pkg="bala" type="evaluate_online" name="online_evaluation" output="screen" required="true">
      <param name="interactive" value="$(arg interactive)"/>
      <param name="test" value="$(arg test)"/>
      <param name="offline" value="$(arg offline)"/>
      <param name="out" value="$(arg out)"/>
      <param name="order_index" value="$(arg order_index)"/>
      <param name="orders" value="$(arg orders)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="test_clips" value="$(arg test_clips)"/>
    </node>
  </group>
</launch>
