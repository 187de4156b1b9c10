<?xml version="1.0"?>
<package format="2">
  <name>asu_eval</name>
  <version>0.1.0</version>
  <description>Evaluation of the ASU runtime against the simulator's ground truth: label targets, confusion matrices, object and pose scoring, the semantic training dataset export, the semantic benchmark and its peers, the plain OctoMap reference insertion and map comparison. No runtime package depends on it.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_sim</depend>
  <depend>asu_fusion</depend>
  <depend>asu_occupancy</depend>
  <depend>asu_semantic</depend>
  <depend>eigen</depend>
  <depend>octomap</depend>
  <depend>libopencv-dev</depend>
  <depend>nlohmann-json3-dev</depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
