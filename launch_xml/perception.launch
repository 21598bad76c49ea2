<!-- cnn_node + lstm_node: /bala/frame -> /bala/noun_vector, /bala/noun_candidates,
     /bala/verb_vector, /bala/verb_candidates.
     Args:
       model_dir    model set of both nodes; empty = $(find bala)/models           (default "")
       device       auto | cpu | cuda                                                (default auto)
       cnn_threads  CPU threads of cnn_node                                          (default 2)
       lstm_threads CPU threads of lstm_node                                         (default 1)
       window       LSTM window in frames; 0 = the trained one                       (default 0)
-->
<launch>
  <arg name="model_dir" default=""/>
  <arg name="device" default="auto"/>
  <arg name="cnn_threads" default="2"/>
  <arg name="lstm_threads" default="1"/>
  <arg name="window" default="0"/>

  <group ns="bala">
    <node pkg="bala" type="cnn_node" name="cnn_node" output="screen">
      <rosparam command="load" file="$(find bala)/config/cnn_node.yaml"/>
      <param name="model_dir" value="$(arg model_dir)"/>
      <param name="device" value="$(arg device)"/>
      <param name="threads" value="$(arg cnn_threads)"/>
    </node>
    <node pkg="bala" type="lstm_node" name="lstm_node" output="screen">
      <rosparam command="load" file="$(find bala)/config/lstm_node.yaml"/>
      <param name="model_dir" value="$(arg model_dir)"/>
      <param name="device" value="$(arg device)"/>
      <param name="threads" value="$(arg lstm_threads)"/>
      <param name="window" value="$(arg window)"/>
    </node>
  </group>
</launch>
