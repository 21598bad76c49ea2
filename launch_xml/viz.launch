<!-- viz: the viz node (overlay, confidence plot and Q heat map images in namespace bala:
     /bala/overlay, /bala/confidence_plot, /bala/q_matrix) and, with rviz:=true, rviz with
     config/bala.rviz (robot, tf, person skeleton, images, knowledge-graph markers, face screen).
     Start it next to the pipeline (bala.launch or demo.launch) and the stand-in or a real Baxter:
       roslaunch bala viz.launch rviz:=true
     Args:
       rviz            also start rviz with the rviz_config file              (default false)
       rviz_config     the rviz configuration                                 (default config/bala.rviz)
       camera_topic    the camera image the overlay is drawn on               (default /cameras/head_camera/image)
       overlay_source  "camera" (camera_topic) or "frame" (/bala/frame, 227x227) (default camera)
       config          the viz node's parameter file                          (default config/viz.yaml)
       output          where the viz node logs: screen or log (its log file)  (default screen)
-->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find bala)/config/bala.rviz"/>
  <arg name="camera_topic" default="/cameras/head_camera/image"/>
  <arg name="overlay_source" default="camera"/>
  <arg name="config" default="$(find bala)/config/viz.yaml"/>
  <arg name="output" default="screen"/>

  <group ns="bala">
    <node pkg="bala" type="viz_node" name="viz" output="$(arg output)">
      <rosparam command="load" file="$(arg config)"/>
      <param name="overlay_source" value="$(arg overlay_source)"/>
      <remap from="camera_image" to="$(arg camera_topic)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
