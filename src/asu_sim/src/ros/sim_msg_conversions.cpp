#include "asu_sim/ros/sim_msg_conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <cstring>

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

void ToCameraInfo(const PinholeCamera& camera, sensor_msgs::CameraInfo* msg) {
  msg->width = camera.width_px;
  msg->height = camera.height_px;
  msg->distortion_model = "plumb_bob";
  msg->D.assign(5, 0.0);
  msg->K = {camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1};
  msg->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  msg->P = {camera.fx_px, 0, camera.cx_px, 0, 0, camera.fy_px, camera.cy_px, 0, 0, 0, 1, 0};
}

PinholeCamera FromCameraInfo(const sensor_msgs::CameraInfo& msg) {
  PinholeCamera camera;
  camera.width_px = static_cast<int>(msg.width);
  camera.height_px = static_cast<int>(msg.height);
  camera.fx_px = msg.K[0];
  camera.cx_px = msg.K[2];
  camera.fy_px = msg.K[4];
  camera.cy_px = msg.K[5];
  return camera;
}

geometry_msgs::Transform ToTransformMsg(const Isometry3d& T) {
  geometry_msgs::Transform msg;
  msg.translation.x = T.translation().x();
  msg.translation.y = T.translation().y();
  msg.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  msg.rotation.x = q.x();
  msg.rotation.y = q.y();
  msg.rotation.z = q.z();
  msg.rotation.w = q.w();
  return msg;
}

Isometry3d FromTransformMsg(const geometry_msgs::Transform& msg) {
  return MakeIsometry(Vector3d(msg.translation.x, msg.translation.y, msg.translation.z),
                      Eigen::Quaterniond(msg.rotation.w, msg.rotation.x, msg.rotation.y, msg.rotation.z));
}

void ToOdometry(const Pose2d& pose, double linear_mps, double angular_radps, nav_msgs::Odometry* msg) {
  const geometry_msgs::Transform t = ToTransformMsg(IsometryFromPose2d(pose));
  msg->pose.pose.position.x = t.translation.x;
  msg->pose.pose.position.y = t.translation.y;
  msg->pose.pose.position.z = 0.0;
  msg->pose.pose.orientation = t.rotation;
  msg->twist.twist.linear.x = linear_mps;
  msg->twist.twist.angular.z = angular_radps;
}

}  // namespace asu::sim::ros_conv
