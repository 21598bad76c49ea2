<!-- For tools/viz_screenshot.py: the stand-in (robot, tf, head camera, face screen), the real
     knowledge_node (fixture graph, fresh database) and q_learner (memory in RAM), and the viz
     node. The tool itself stands in for perception (word candidates) and for the teacher. -->
<launch>
  <arg name="work_dir" default="/tmp/bala_viz_screenshot"/>
  <include file="$(find bala)/launch_xml/standin.launch">
    <arg name="chest_camera" value="false"/>
    <arg name="observer" value="false"/>
  </include>
  <group ns="bala">
    <node pkg="bala" type="knowledge_node" name="knowledge_node" output="log" required="true">
      <rosparam command="load" file="$(find bala)/config/knowledge_node.yaml"/>
      <param name="database" value="$(arg work_dir)/knowledge.db"/>
      <param name="initial_graph" value="$(find bala)/test/fixtures/knowledge/index.json"/>
      <param name="window" value="1.5"/>
    </node>
    <node pkg="bala" type="q_learner" name="q_learner" output="log" required="true">
      <rosparam command="load" file="$(find bala)/config/q_learner.yaml"/>
      <param name="database_path" value=""/>
      <param name="ask_after_frames" value="6"/>
      <param name="cooldown" value="1.5"/>
    </node>
  </group>
  <include file="$(find bala)/launch_xml/viz.launch"/>
</launch>
