<!-- frame_capture alone: samples a camera at one frame per period into <namespace>/frame.
     Args:
       image_topic  camera image topic to sample                (default /cameras/head_camera/image)
       manager      nodelet manager to load into; empty = standalone node (default "")
       config       parameter file                              (default $(find bala)/config/frame_capture.yaml)
       period       seconds between kept frames                 (default 0.1)
       namespace    namespace of the node (output: <namespace>/frame)      (default bala)
       output       where the node logs: screen or log (its log file)      (default screen)
-->
<launch>
  <arg name="image_topic" default="/cameras/head_camera/image"/>
  <arg name="manager" default=""/>
  <arg name="config" default="$(find bala)/config/frame_capture.yaml"/>
  <arg name="period" default="0.1"/>
  <arg name="namespace" default="bala"/>
  <arg name="output" default="screen"/>

  <group ns="$(arg namespace)">
    <node unless="$(eval manager != '')" pkg="bala" type="frame_capture" name="frame_capture" output="$(arg output)">
      <rosparam command="load" file="$(arg config)"/>
      <param name="image_topic" value="$(arg image_topic)"/>
      <param name="period" value="$(arg period)"/>
    </node>
    <node if="$(eval manager != '')" pkg="nodelet" type="nodelet" name="frame_capture" output="$(arg output)"
          args="load bala/FrameCapture $(arg manager)">
      <rosparam command="load" file="$(arg config)"/>
      <param name="image_topic" value="$(arg image_topic)"/>
      <param name="period" value="$(arg period)"/>
    </node>
  </group>
</launch>
