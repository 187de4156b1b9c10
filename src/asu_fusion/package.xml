<?xml version="1.0"?>
<package format="2">
  <name>asu_fusion</name>
  <version>0.1.0</version>
  <description>Sparse block-hashed TSDF fusion of RGB-D frames with changed-block tracking, incremental marching cubes, volume save/load; its ROS node.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>pcl_conversions</depend>
  <depend>eigen</depend>
  <depend>libpcl-all-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>asu_sim</test_depend>
</package>
