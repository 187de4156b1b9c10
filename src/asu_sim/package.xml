<?xml version="1.0"?>
<package format="2">
  <name>asu_sim</name>
  <version>0.1.0</version>
  <description>ODE-based robot simulator for ASU: procedural houses and Gazebo world import with ground-truth labels, a differential-drive robot with a pan camera, a Kinect-v1-like RGB-D + label renderer, and its ROS node.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
