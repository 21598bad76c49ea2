<!-- q_learner alone: the dynamic Q matrix over /bala/words; publishes /bala/belief and
     /bala/scene_events, calls /bala/ask_human, serves /bala/{label,forget,list_scenes,save,reset}.
     Args:
       database_path  SQLite memory            (default $ROS_HOME/bala/q_matrix.sqlite, via the node's default)
       config         parameter file           (default $(find bala)/config/q_learner.yaml)
       respawn        restart the node if it dies (default true: the memory survives, see doc/learner.md, "The memory")
-->
<launch>
  <arg name="database_path" default=""/>
  <arg name="config" default="$(find bala)/config/q_learner.yaml"/>
  <arg name="respawn" default="true"/>

  <group ns="bala">
    <node pkg="bala" type="q_learner" name="q_learner" output="screen" respawn="$(arg respawn)">
      <rosparam command="load" file="$(arg config)"/>
      <param if="$(eval database_path != '')" name="database_path" value="$(arg database_path)"/>
    </node>
  </group>
</launch>
