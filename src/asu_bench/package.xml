<?xml version="1.0"?>
<package format="2">
  <name>asu_bench</name>
  <version>0.1.0</version>
  <description>Headless, ROS-free benchmarks of the ASU cores on seeded workloads (mapping, the planner's replanning, the whole exploration loop).</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_sim</depend>
  <depend>asu_fusion</depend>
  <depend>asu_occupancy</depend>
  <depend>asu_semantic</depend>
  <depend>asu_eval</depend>
  <depend>asu_planner</depend>
  <depend>libopencv-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
