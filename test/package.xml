<?xml version="1.0"?>
<package format="2">
  <name>asu_system_tests</name>
  <version>0.1.0</version>
  <description>System-level rostests of the ASU stack: nodes wired together as a user runs them.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-numpy</test_depend>
  <exec_depend>asu_sim</exec_depend>
  <exec_depend>asu_msgs</exec_depend>
  <exec_depend>asu_fusion</exec_depend>
  <exec_depend>asu_occupancy</exec_depend>
  <exec_depend>asu_semantic</exec_depend>
  <exec_depend>asu_planner</exec_depend>
</package>
