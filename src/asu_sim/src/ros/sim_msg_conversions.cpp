#include "asu_sim/ros/sim_msg_conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <cstring>

#include "asu_ros_common/ros/conversions.h"

namespace asu::sim::ros_conv {
namespace {

template <typename T>
void FillImage(const RenderedFrame& frame, const std::vector<T>& data, int channels,
               const std::string& encoding, sensor_msgs::Image* msg) {
  msg->width = frame.width_px;
  msg->height = frame.height_px;
  msg->encoding = encoding;
  msg->is_bigendian = 0;
  msg->step = static_cast<std::uint32_t>(frame.width_px * channels * sizeof(T));
  msg->data.resize(data.size() * sizeof(T));
  std::memcpy(msg->data.data(), data.data(), msg->data.size());
}

}  // namespace

void ToRgbImage(const RenderedFrame& frame, sensor_msgs::Image* msg) {
  FillImage(frame, frame.rgb, 3, sensor_msgs::image_encodings::RGB8, msg);
}
void ToDepthImage(const RenderedFrame& frame, sensor_msgs::Image* msg) {
  FillImage(frame, frame.depth_m, 1, sensor_msgs::image_encodings::TYPE_32FC1, msg);
}
void ToClassImage(const RenderedFrame& frame, sensor_msgs::Image* msg) {
  FillImage(frame, frame.class_id, 1, sensor_msgs::image_encodings::TYPE_16UC1, msg);
}
void ToInstanceImage(const RenderedFrame& frame, sensor_msgs::Image* msg) {
  FillImage(frame, frame.instance_id, 1, sensor_msgs::image_encodings::TYPE_16UC1, msg);
}

void ToOdometry(const Pose2d& pose, double linear_mps, double angular_radps, nav_msgs::Odometry* msg) {
  const geometry_msgs::Transform t = ros_common::ToTransformMsg(IsometryFromPose2d(pose));
  msg->pose.pose.position.x = t.translation.x;
  msg->pose.pose.position.y = t.translation.y;
  msg->pose.pose.position.z = 0.0;
  msg->pose.pose.orientation = t.rotation;
  msg->twist.twist.linear.x = linear_mps;
  msg->twist.twist.angular.z = angular_radps;
}

}  // namespace asu::sim::ros_conv
