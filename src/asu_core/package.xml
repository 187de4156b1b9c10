<?xml version="1.0"?>
<package format="2">
  <name>asu_core</name>
  <version>0.1.0</version>
  <description>ROS-free vocabulary shared by all ASU packages: transforms, pinhole camera, class catalog, voxel grid indexing, depth image views, plain 2-D grids and their distance transform, status, timing.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <test_depend>rosunit</test_depend>
</package>
