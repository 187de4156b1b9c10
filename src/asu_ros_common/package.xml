<?xml version="1.0"?>
<package format="2">
  <name>asu_ros_common</name>
  <version>0.1.0</version>
  <description>Helpers shared by the ASU nodes' ROS adapters: typed private-parameter reading that names the parameter, camera_info and transform conversions, the depth image decoder.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <test_depend>rosunit</test_depend>
</package>
