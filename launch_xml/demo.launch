<!-- demo.launch: the paper's story live on the stand-in (make demo).
     The stand-in plays the robot, the room and a person; the full pipeline learns with a
     teacher; demo_director switches the person's scenes (config/demo.yaml), narrates each
     question, answer and learned scene, and ends the launch with a summary.
     Args:
       gui          also open rviz with config/bala.rviz                           (default false)
       teacher      simulated (the stand-in's simulated cooperator) or console (you) (default simulated)
       memory_dir   fresh folder for the demo's learned memory                      (required by make demo;
                                                              default $(optenv ROS_HOME /tmp)/bala_demo)
       model_dir    model set; empty = the package's models/                        (default "")
       story        the story file                                 (default $(find bala)/config/demo.yaml)
       summary_file where the director writes its JSON summary; "" = none          (default "")
       seed         stand-in world seed                                            (default 0)
       viz          run the viz node (overlay, confidence plot, Q heat map)        (default true)
       record       bag file prefix: record the run with record.launch; "" = none  (default "")
       required     the launch ends when the director ends (false in rostests)     (default true)
       node_output  where the other nodes log: log (their log files) or screen     (default log)
-->
<launch>
  <arg name="gui" default="false"/>
  <arg name="teacher" default="simulated"/>
  <arg name="memory_dir" default="$(optenv ROS_HOME /tmp)/bala_demo"/>
  <arg name="model_dir" default=""/>
  <arg name="story" default="$(find bala)/config/demo.yaml"/>
  <arg name="summary_file" default=""/>
  <arg name="seed" default="0"/>
  <arg name="viz" default="true"/>
  <arg name="record" default=""/>
  <arg name="required" default="true"/>
  <arg name="node_output" default="log"/>

  <include file="$(find bala)/launch_xml/standin.launch">
    <arg name="rviz" value="false"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="output" value="$(arg node_output)"/>
  </include>

  <include file="$(find bala)/launch_xml/bala.launch">
    <arg name="teacher" value="$(arg teacher)"/>
    <arg name="memory_dir" value="$(arg memory_dir)"/>
    <arg name="model_dir" value="$(arg model_dir)"/>
    <arg name="output" value="$(arg node_output)"/>
  </include>

  <include if="$(arg viz)" file="$(find bala)/launch_xml/viz.launch">
    <arg name="rviz" value="$(arg gui)"/>
    <arg name="output" value="$(arg node_output)"/>
  </include>

  <include unless="$(eval record == '')" file="$(find bala)/launch_xml/record.launch">
    <arg name="bag" value="$(arg record)"/>
  </include>
  <group ns="bala">
    <node pkg="bala" type="demo_director" name="demo_director" output="screen" required="$(arg required)">
      <param name="story" value="$(arg story)"/>
      <param name="summary_file" value="$(arg summary_file)"/>
      <param name="memory_dir" value="$(arg memory_dir)"/>
      <!-- a finished story ends the launch as Ctrl-C does (a required node that exits is reported as died) -->
      <param name="end_launch" value="$(arg required)"/>
    </node>
  </group>
</launch>
