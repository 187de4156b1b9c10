<?xml version="1.0"?>
<package format="2">
  <name>asu_occupancy</name>
  <version>0.1.0</version>
  <description>OctoMap occupancy with fast frame insertion, incremental frontiers, 2-D obstacle map with distances, occupancy entropy; its ROS node.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <depend>eigen</depend>
  <depend>octomap</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>asu_sim</test_depend>
  <test_depend>rospy</test_depend>
</package>
