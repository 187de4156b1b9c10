<?xml version="1.0"?>
<package format="2">
  <name>asu_telemetry</name>
  <version>0.1.0</version>
  <description>Telemetry for ASU: LCM types (lcm-gen at build time), the ROS to LCM bridge (pose, planner, map statistics, node health from /diagnostics, rate limited per channel), a live terminal monitor over LCM, and a headless report tool for LCM logs and rosbags (report.md, PNG plots, top-down map).</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>liblcm-dev</depend>
  <depend>libglib2.0-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <exec_depend>liblcm-bin</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-rosbag</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>asu_sim</test_depend>
  <test_depend>asu_fusion</test_depend>
  <test_depend>asu_occupancy</test_depend>
  <test_depend>python3-diagnostic-msgs</test_depend>
</package>
