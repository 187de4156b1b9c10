<?xml version="1.0"?>
<package format="2">
  <name>asu_recordings</name>
  <version>0.1.0</version>
  <description>Readers of recorded RGB-D dataset layouts (TUM RGB-D, Redwood / ICL-NUIM as distributed for Open3D, 7-Scenes), a RANSAC floor fit that puts the map gravity-aligned with the floor at z = 0, and the player node that publishes a recording like a camera driver (or writes a rosbag).</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_ros_common</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>asu_sim</test_depend>
</package>
