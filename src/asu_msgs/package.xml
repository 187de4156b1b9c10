<?xml version="1.0"?>
<package format="2">
  <name>asu_msgs</name>
  <version>0.1.0</version>
  <description>ASU messages and services (definitions only, no code).</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
</package>
