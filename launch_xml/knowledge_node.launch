<!-- knowledge_node alone, in namespace bala: noun/verb candidates in, /bala/words out.
     Parameters: config/knowledge_node.yaml. -->
<launch>
  <arg name="database" default="" doc="knowledge-graph SQLite file; empty: $ROS_HOME/bala/knowledge.db"/>
  <arg name="initial_graph" default="" doc="graph .db or corpus that fills a new database"/>
  <arg name="respawn" default="true"/>
  <group ns="bala">
    <node pkg="bala" type="knowledge_node" name="knowledge_node" output="screen" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find bala)/config/knowledge_node.yaml"/>
      <param name="database" value="$(arg database)"/>
      <param name="initial_graph" value="$(arg initial_graph)"/>
    </node>
  </group>
</launch>
