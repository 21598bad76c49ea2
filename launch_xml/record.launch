<!-- record.launch: records what the learner saw and was told, for replay.launch.
     Records the sampled frames (/bala/frame, 227x227 at 10 Hz: about 1.5 MB/s), the questions
     and answers (/bala/interactions), the beliefs (/bala/belief) and, when present, the
     stand-in's ground truth (/standin/scene, for evaluation only), tf and joint states.
     Args:
       bag           bag file prefix; rosbag adds the date                         (default bala)
       camera_topic  also record this camera topic (large); "" = only the frames  (default "")
       extra_topics  more topics to record, space-separated                        (default "")
-->
<launch>
  <arg name="bag" default="bala"/>
  <arg name="camera_topic" default=""/>
  <arg name="extra_topics" default=""/>
  <node pkg="rosbag" type="record" name="bala_record" output="screen"
        args="-o $(arg bag) --lz4 /bala/frame /bala/interactions /bala/belief /standin/scene /tf /tf_static
              /robot/joint_states $(arg camera_topic) $(arg extra_topics)"/>
</launch>
