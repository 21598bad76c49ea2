<!-- replay.launch: learns from a recording (record.launch), with the recorded answers.
     The bag is played on simulated time; its frames feed a fresh pipeline (frame_capture
     resamples them), and replay_teacher answers the new learner's questions with the answers
     recorded for the same moments. The recorded beliefs are kept on /bala/recorded_belief for
     comparison; learned memory goes to memory_dir, never to the robot's own memory.
     Args:
       bag          the bag file to play (rosbag play refuses to start without one)    (default "")
       memory_dir   folder for the replayed run's memory; give a fresh one per replay
                    (the default is kept apart from the robot's own memory)
                                                 (default $(optenv ROS_HOME /tmp)/bala_replay)
       image_topic  topic the pipeline samples: the recorded frames, or a recorded
                    camera topic such as /cameras/head_camera/image        (default /bala/recorded_frame)
       rate         playback rate factor                                                (default 1.0)
       model_dir    model set; empty = the package's models/                            (default "")
-->
<launch>
  <arg name="bag" default=""/>
  <arg name="memory_dir" default="$(optenv ROS_HOME /tmp)/bala_replay"/>
  <arg name="image_topic" default="/bala/recorded_frame"/>
  <arg name="rate" default="1.0"/>
  <arg name="model_dir" default=""/>

  <param name="use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="bala_replay" output="screen" required="true"
        args="--clock --rate $(arg rate) $(arg bag)">
    <remap from="/bala/frame" to="/bala/recorded_frame"/>
    <remap from="/bala/interactions" to="/bala/recorded_interactions"/>
    <remap from="/bala/belief" to="/bala/recorded_belief"/>
  </node>

  <include file="$(find bala)/launch_xml/bala.launch">
    <arg name="image_topic" value="$(arg image_topic)"/>
    <arg name="teacher" value="replay"/>
    <arg name="memory_dir" value="$(arg memory_dir)"/>
    <arg name="model_dir" value="$(arg model_dir)"/>
  </include>
</launch>
