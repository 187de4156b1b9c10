<?xml version="1.0"?>
<package format="2">
  <name>asu_planner</name>
  <version>0.1.0</version>
  <description>Active scene understanding planner: entropy map (geometry + semantics), view scoring field, next best view, joint path + camera A*, path follower, baselines; its ROS node.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_occupancy</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <depend>eigen</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>nlohmann-json3-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>asu_sim</test_depend>
  <test_depend>asu_fusion</test_depend>
  <test_depend>asu_semantic</test_depend>
  <test_depend>rospy</test_depend>
</package>
