<?xml version="1.0"?>
<package format="2">
  <name>asu_semantic</name>
  <version>0.1.0</version>
  <description>Per-voxel semantic labelling of the TSDF volume by our own trained 3-D CNN (ONNX, run by OpenCV DNN), recomputed incrementally per block; object instances; the training pipeline (its dataset tool and the benchmark: asu_eval); its ROS node.</description>
  <maintainer email="dev@asu.local">ASU developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asu_core</depend>
  <depend>asu_fusion</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>asu_msgs</depend>
  <depend>asu_ros_common</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <!-- the pipeline rostest feeds the node from the simulator and the fusion node -->
  <test_depend>asu_sim</test_depend>
  <test_depend>rospy</test_depend>
</package>
