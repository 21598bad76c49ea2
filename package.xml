<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bala</name>
  <version>0.2.0</version>
  <description>
    Brain-inspired Active Learning Architecture (BALA) for a Baxter robot: a CNN
    (visual pathway), an LSTM (hippocampus pathway), a bag-of-words knowledge graph
    (prefrontal cortex) and a dynamic Q matrix (basal ganglia) that recognise
    procedural scenes in a camera stream, notice new ones, ask a human Yes/No and
    learn them incrementally. Ships a Bullet-physics stand-in for Baxter.
  </description>
  <maintainer email="bala@example.org">bala developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>image_transport</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>libopencv-dev</depend>
  <depend>sqlite3</depend>  <!-- rosdep key of libsqlite3-dev: q_learner's memory -->
  <!-- standin -->
  <depend>baxter_core_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>roslib</depend>
  <depend>tf2_ros</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-nltk</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>wordnet-base</exec_depend>
  <!-- perception: cnn_node, lstm_node, pretraining, importers -->
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>

  <!-- knowledge_node (rospy): graph markers for rviz -->
  <exec_depend>visualization_msgs</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-torchvision</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
