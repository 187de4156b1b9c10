// Poses, targets, paths and collisions (ros_conversions.h).
#include <cmath>
#include <string>

#include "asu_telemetry/ros/ros_conversions.h"

namespace asu::telemetry::ros_conv {

namespace {

bool Finite(const geometry_msgs::Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

geometry_msgs::Quaternion QuaternionFromYaw(double yaw_rad) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

std::string Where(const std::string& frame_id) { return " (frame '" + frame_id + "')"; }

}  // namespace

Status YawFromQuaternion(const geometry_msgs::Quaternion& q, double* yaw_rad) {
  const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!std::isfinite(n2)) return Status::Error("quaternion is not finite");
  if (n2 < 1e-12) return Status::Error("quaternion is zero");
  // Scale-free form of the ZYX yaw.
  *yaw_rad =
      std::atan2(2.0 * (q.w * q.z + q.x * q.y), q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z);
  return Status::Ok();
}

Status FromRos(const nav_msgs::Odometry& msg, PoseSource source, double pan_rad, RobotPose* out) {
  const geometry_msgs::Pose& p = msg.pose.pose;
  if (!Finite(p.position))
    return Status::Error("position is not finite" + Where(msg.header.frame_id));
  double yaw = 0.0;
  if (Status s = YawFromQuaternion(p.orientation, &yaw); !s.ok()) {
    return Status::Error(s.message() + Where(msg.header.frame_id));
  }
  const double v = msg.twist.twist.linear.x, w = msg.twist.twist.angular.z;
  if (!std::isfinite(v) || !std::isfinite(w)) {
    return Status::Error("twist is not finite" + Where(msg.header.frame_id));
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->source = source;
  out->frame_id = msg.header.frame_id;
  out->child_frame_id = msg.child_frame_id;
  out->x_m = p.position.x;
  out->y_m = p.position.y;
  out->z_m = p.position.z;
  out->yaw_rad = yaw;
  out->pan_rad = pan_rad;
  out->linear_mps = v;
  out->angular_radps = w;
  return Status::Ok();
}

Status FromRos(const geometry_msgs::TransformStamped& T_map_base, double pan_rad, RobotPose* out) {
  const geometry_msgs::Vector3& t = T_map_base.transform.translation;
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) {
    return Status::Error("transform " + T_map_base.header.frame_id + " -> " +
                         T_map_base.child_frame_id + " is not finite");
  }
  double yaw = 0.0;
  if (Status s = YawFromQuaternion(T_map_base.transform.rotation, &yaw); !s.ok()) {
    return Status::Error("transform " + T_map_base.header.frame_id + " -> " +
                         T_map_base.child_frame_id + ": " + s.message());
  }
  out->stamp_s = T_map_base.header.stamp.toSec();
  out->source = PoseSource::kTf;
  out->frame_id = T_map_base.header.frame_id;
  out->child_frame_id = T_map_base.child_frame_id;
  out->x_m = t.x;
  out->y_m = t.y;
  out->z_m = t.z;
  out->yaw_rad = yaw;
  out->pan_rad = pan_rad;
  out->linear_mps = kUnknown;
  out->angular_radps = kUnknown;
  return Status::Ok();
}

void ToRos(const RobotPose& in, nav_msgs::Odometry* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = in.frame_id;
  out->child_frame_id = in.child_frame_id;
  out->pose.pose.position.x = in.x_m;
  out->pose.pose.position.y = in.y_m;
  out->pose.pose.position.z = in.z_m;
  out->pose.pose.orientation = QuaternionFromYaw(in.yaw_rad);
  out->twist.twist.linear.x = std::isfinite(in.linear_mps) ? in.linear_mps : 0.0;
  out->twist.twist.angular.z = std::isfinite(in.angular_radps) ? in.angular_radps : 0.0;
}

Status FromRos(const asu_msgs::CollisionEvent& msg, Collision* out) {
  out->stamp_s = msg.header.stamp.toSec();
  out->x_m = msg.position.x;
  out->y_m = msg.position.y;
  out->z_m = msg.position.z;
  out->instance_id = msg.instance_id;
  out->class_id = msg.class_id;
  out->object_name = msg.object_name;
  out->total_collisions = msg.total_collisions;
  return Status::Ok();
}

void ToRos(const Collision& in, asu_msgs::CollisionEvent* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = "map";
  out->position.x = in.x_m;
  out->position.y = in.y_m;
  out->position.z = in.z_m;
  out->instance_id = static_cast<std::uint16_t>(in.instance_id);
  out->class_id = static_cast<std::uint16_t>(in.class_id);
  out->object_name = in.object_name;
  out->total_collisions = static_cast<std::uint32_t>(in.total_collisions);
}

Status FromRos(const geometry_msgs::PoseStamped& msg, NbvTarget* out) {
  if (!Finite(msg.pose.position)) return Status::Error("NBV position is not finite");
  double yaw = 0.0;
  if (Status s = YawFromQuaternion(msg.pose.orientation, &yaw); !s.ok()) {
    return Status::Error("NBV orientation: " + s.message());
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->frame_id = msg.header.frame_id;
  out->x_m = msg.pose.position.x;
  out->y_m = msg.pose.position.y;
  out->z_m = msg.pose.position.z;
  out->yaw_rad = yaw;
  return Status::Ok();
}

void ToRos(const NbvTarget& in, geometry_msgs::PoseStamped* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = in.frame_id;
  out->pose.position.x = in.x_m;
  out->pose.position.y = in.y_m;
  out->pose.position.z = in.z_m;
  out->pose.orientation = QuaternionFromYaw(in.yaw_rad);
}

Status FromRos(const nav_msgs::Path& msg, int max_poses, PlanSummary* out) {
  const size_t n = msg.poses.size();
  std::vector<PathPoint> all(n);
  double length_m = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const geometry_msgs::Pose& p = msg.poses[i].pose;
    if (!Finite(p.position)) {
      return Status::Error("path pose " + std::to_string(i) + " of " + std::to_string(n) +
                           " is not finite");
    }
    double yaw = 0.0;
    if (Status s = YawFromQuaternion(p.orientation, &yaw); !s.ok()) {
      return Status::Error("path pose " + std::to_string(i) + ": " + s.message());
    }
    all[i] = {p.position.x, p.position.y, yaw};
    if (i > 0) length_m += std::hypot(all[i].x_m - all[i - 1].x_m, all[i].y_m - all[i - 1].y_m);
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->frame_id = msg.header.frame_id;
  out->total_poses = static_cast<int>(n);
  out->length_m = length_m;
  const size_t m = static_cast<size_t>(std::max(2, max_poses));
  if (n <= m) {
    out->poses = std::move(all);
    return Status::Ok();
  }
  out->poses.resize(m);
  for (size_t i = 0; i < m; ++i) {
    out->poses[i] =
        all[static_cast<size_t>(std::llround(static_cast<double>(i) * (n - 1) / (m - 1)))];
  }
  return Status::Ok();
}

void ToRos(const PlanSummary& in, nav_msgs::Path* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = in.frame_id;
  out->poses.resize(in.poses.size());
  for (size_t i = 0; i < in.poses.size(); ++i) {
    geometry_msgs::PoseStamped& p = out->poses[i];
    p.header = out->header;
    p.pose.position.x = in.poses[i].x_m;
    p.pose.position.y = in.poses[i].y_m;
    p.pose.orientation = QuaternionFromYaw(in.poses[i].yaw_rad);
  }
}

}  // namespace asu::telemetry::ros_conv
