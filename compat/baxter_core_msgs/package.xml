<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>baxter_core_msgs</name>
  <version>1.2.0</version>
  <description>
    Interface-compatible copy of the whole baxter_core_msgs of the Baxter SDK 1.2.0, written
    for bala from the published field lists: every message and service type, with the same
    names, fields, constants and md5sums, so that Baxter SDK tools talk to bala's stand-in
    unchanged. Built only when no other baxter_core_msgs is found.
  </description>
  <maintainer email="bala@example.org">bala developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
