#include "asu_ros_common/ros/conversions.h"

#include <cmath>

namespace asu::ros_common {

void ToCameraInfo(const PinholeCamera& camera, sensor_msgs::CameraInfo* msg) {
  msg->width = camera.width_px;
  msg->height = camera.height_px;
  msg->distortion_model = "plumb_bob";
  msg->D.assign(5, 0.0);
  msg->K = {camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1};
  msg->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  msg->P = {camera.fx_px, 0, camera.cx_px, 0, 0, camera.fy_px, camera.cy_px, 0, 0, 0, 1, 0};
}

namespace {
// Coefficients this small change no pixel by a measurable amount; drivers publish exact zeros.
constexpr double kMaxIgnoredDistortion = 1e-9;
}  // namespace

Status CameraFromCameraInfo(const sensor_msgs::CameraInfo& msg, PinholeCamera* camera) {
  PinholeCamera c;
  c.width_px = static_cast<int>(msg.width);
  c.height_px = static_cast<int>(msg.height);
  c.fx_px = msg.K[0];
  c.cx_px = msg.K[2];
  c.fy_px = msg.K[4];
  c.cy_px = msg.K[5];
  if (Status s = c.validate(); !s.ok()) return Status::Error("camera_info: " + s.message());
  for (double d : msg.D) {
    if (!(std::abs(d) <= kMaxIgnoredDistortion)) {
      return Status::Error(
          "camera_info: distortion model '" + msg.distortion_model +
          "' with non-zero coefficients: these nodes take rectified, registered images; use the "
          "driver's rectified topics (openni2_launch / freenect: camera/depth_registered/image_raw "
          "and camera/rgb/image_rect_color; realsense2_camera: "
          "camera/aligned_depth_to_color/image_raw and camera/color/image_raw with "
          "align_depth:=true) or image_proc's image_rect");
    }
  }
  *camera = c;
  return Status::Ok();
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

Isometry3d IsometryFromTransformMsg(const geometry_msgs::Transform& msg) {
  return MakeIsometry(Vector3d(msg.translation.x, msg.translation.y, msg.translation.z),
                      Eigen::Quaterniond(msg.rotation.w, msg.rotation.x, msg.rotation.y, msg.rotation.z));
}

}  // namespace asu::ros_common
