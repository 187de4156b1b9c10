// rosrun asu_recordings asu_save_labelled_surface _path:=OUT.ply [_shares_path:=OUT.json]
// [_timeout_s:=30]: waits for the (latched) `semantic/cloud` of asu_semantic_node, writes the
// labelled surface as a PLY with a class field and the class shares as JSON, and exits (1 when
// no cloud came within the timeout, wall time, or a file could not be written).
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <fstream>
#include <iostream>
#include <string>

#include "asu_recordings/ros/labelled_cloud_msg.h"
#include "asu_ros_common/ros/param_reader.h"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") {
      std::cout << "usage: rosrun asu_recordings asu_save_labelled_surface _path:=OUT.ply "
                   "[_shares_path:=OUT.json] [_timeout_s:=30]\n"
                   "  writes the latched semantic/cloud of asu_semantic_node as a PLY with a class "
                   "field, and the class shares as JSON\n";
      return 0;
    }
  }
  ros::init(argc, argv, "asu_save_labelled_surface");
  ros::NodeHandle nh, nh_private("~");
  std::string path, shares_path, e;
  double timeout_s = 30.0;
  if (!asu::ros_common::ReadParam(nh_private, "path", &path, &e) ||
      !asu::ros_common::ReadParam(nh_private, "shares_path", &shares_path, &e) ||
      !asu::ros_common::ReadParam(nh_private, "timeout_s", &timeout_s, &e)) {
    ROS_FATAL("asu_save_labelled_surface: %s", e.c_str());
    return 1;
  }
  if (path.empty() || !(timeout_s > 0.0)) {
    ROS_FATAL("asu_save_labelled_surface: parameter ~path is required and ~timeout_s must be > 0");
    return 1;
  }
  sensor_msgs::PointCloud2ConstPtr cloud;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>(
      "semantic/cloud", 1, [&cloud](const sensor_msgs::PointCloud2ConstPtr& m) { cloud = m; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && !cloud && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  if (!cloud) {
    ROS_ERROR("asu_save_labelled_surface: no message on %s within %.0f s", sub.getTopic().c_str(),
              timeout_s);
    return 1;
  }
  std::vector<asu::recordings::LabelledPoint> points;
  asu::Status s = asu::recordings::ros_conv::FromSemanticCloudMsg(*cloud, &points);
  if (s.ok()) s = asu::recordings::SaveLabelledPly(path, points);
  if (s.ok() && !shares_path.empty()) {
    std::ofstream out(shares_path);
    out << asu::recordings::ClassSharesJson(points);
    if (!out) s = asu::Status::Error("cannot write " + shares_path);
  }
  if (!s.ok()) {
    ROS_ERROR("asu_save_labelled_surface: %s", s.message().c_str());
    return 1;
  }
  ROS_INFO("asu_save_labelled_surface: %zu labelled voxels written to %s", points.size(),
           path.c_str());
  return 0;
}
