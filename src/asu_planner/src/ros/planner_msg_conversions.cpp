#include "asu_planner/ros/planner_msg_conversions.h"

#include <cmath>
#include <limits>

namespace asu::planner::ros_conv {

namespace {

void SetYaw(double yaw_rad, geometry_msgs::Quaternion* q) {
  q->x = 0.0;
  q->y = 0.0;
  q->z = std::sin(0.5 * yaw_rad);
  q->w = std::cos(0.5 * yaw_rad);
}

}  // namespace

double YawOfQuaternion(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

void ToPoseMsg(const ViewCandidate& view, geometry_msgs::Pose* pose) {
  pose->position.x = view.x_m;
  pose->position.y = view.y_m;
  pose->position.z = 0.0;
  SetYaw(view.azimuth_rad, &pose->orientation);
}

void ToPathMsg(const LatticePlan& plan, const std_msgs::Header& header, nav_msgs::Path* msg) {
  msg->header = header;
  msg->poses.clear();
  msg->poses.reserve(plan.poses.size());
  for (const LatticePose& p : plan.poses) {
    geometry_msgs::PoseStamped ps;
    ps.header = header;
    ps.pose.position.x = p.x_m;
    ps.pose.position.y = p.y_m;
    SetYaw(p.azimuth_rad, &ps.pose.orientation);
    msg->poses.push_back(ps);
  }
}

Status FromPathMsg(const nav_msgs::Path& msg, LatticePlan* plan) {
  LatticePlan out;
  for (std::size_t i = 0; i < msg.poses.size(); ++i) {
    const geometry_msgs::Pose& p = msg.poses[i].pose;
    const geometry_msgs::Quaternion& q = p.orientation;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !std::isfinite(q.x) ||
        !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
      return Status::Error("path pose " + std::to_string(i) + " is not finite");
    }
    LatticePose lp;
    lp.x_m = p.position.x;
    lp.y_m = p.position.y;
    lp.azimuth_rad = YawOfQuaternion(q.x, q.y, q.z, q.w);
    if (!out.poses.empty()) {
      out.length_m += std::hypot(lp.x_m - out.poses.back().x_m, lp.y_m - out.poses.back().y_m);
    }
    out.poses.push_back(lp);
  }
  *plan = std::move(out);
  return Status::Ok();
}

void ToStatusMsg(const PlannerStatusReport& r, asu_msgs::PlannerStatus* msg) {
  msg->state = PlannerStateName(r.state);
  msg->reason = r.reason;
  msg->total_entropy_nats = r.total_information_nats;
  msg->coverage_fraction = r.coverage_fraction;
  msg->stage_names = {"entropy", "vsf", "nbv", "tour", "astar"};
  msg->stage_ms = {r.stages.entropy_ms, r.stages.vsf_ms, r.stages.nbv_ms, r.stages.tour_ms,
                   r.stages.astar_ms};
  msg->nbv_targets = r.nbv_targets;
  msg->nbv_reached = r.nbv_reached;
}

void ToVsfMsg(const ExplorationPlanner& planner, asu_msgs::ViewScoringField* msg) {
  const ViewScoringField& field = planner.field();
  const int bins = field.config().azimuth_bins;
  msg->cell_m = field.config().cell_m;
  msg->azimuth_bins = static_cast<std::uint16_t>(bins);
  msg->camera_height_m = field.config().camera_height_m;
  msg->positions.clear();
  msg->gain.clear();
  msg->score.clear();
  msg->travel_distance_m.clear();
  msg->nbv_position_index = -1;
  msg->nbv_bin = 0;
  const std::vector<PositionIndex> positions = field.positions();
  msg->positions.reserve(2 * positions.size());
  msg->gain.reserve(positions.size() * bins);
  msg->score.reserve(positions.size() * bins);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const PositionIndex& p = positions[i];
    const Eigen::Vector2d c = field.centerOf(p);
    const double d = planner.travel().distanceM(c.x(), c.y());
    msg->positions.push_back(p.x);
    msg->positions.push_back(p.y);
    msg->travel_distance_m.push_back(static_cast<float>(d));
    for (int b = 0; b < bins; ++b) {
      const double g = field.gain(p, b);
      msg->gain.push_back(static_cast<float>(g));
      msg->score.push_back(static_cast<float>(field.score(g, d)));
    }
    if (planner.target() && planner.target()->position == p) {
      msg->nbv_position_index = static_cast<int>(i);
      msg->nbv_bin = static_cast<std::uint16_t>(planner.target()->bin);
    }
  }
}

Status ToSemanticBlockView(const asu_msgs::SemanticBlock& msg, int block_size_voxels,
                           int num_classes, SemanticBlockView* view) {
  const std::size_t n = msg.voxels.size();
  const std::size_t nc = static_cast<std::size_t>(num_classes);
  if (num_classes <= 0) return Status::Error("num_classes must be positive");
  if (msg.prob.size() != n * nc || msg.prev_prob.size() != n * nc || msg.has_prev.size() != n) {
    return Status::Error("block (" + std::to_string(msg.index[0]) + ", " +
                         std::to_string(msg.index[1]) + ", " + std::to_string(msg.index[2]) +
                         "): array lengths disagree with its " + std::to_string(n) + " voxels");
  }
  const int volume = block_size_voxels * block_size_voxels * block_size_voxels;
  for (std::uint16_t v : msg.voxels) {
    if (v >= volume) return Status::Error("voxel index " + std::to_string(v) + " outside the block");
  }
  for (float p : msg.prob) {
    if (!std::isfinite(p) || p < 0.f || p > 1.f) return Status::Error("probability not in [0, 1]");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!msg.has_prev[i]) continue;
    for (std::size_t k = 0; k < nc; ++k) {
      const float p = msg.prev_prob[i * nc + k];
      if (!std::isfinite(p) || p < 0.f || p > 1.f) {
        return Status::Error("previous probability not in [0, 1]");
      }
    }
  }
  view->index = BlockIndex(msg.index[0], msg.index[1], msg.index[2]);
  view->block_size_voxels = block_size_voxels;
  view->num_classes = num_classes;
  view->num_voxels = n;
  view->voxels = msg.voxels.data();
  view->prob = msg.prob.data();
  view->prev_prob = msg.prev_prob.data();
  view->has_prev = msg.has_prev.data();
  return Status::Ok();
}

}  // namespace asu::planner::ros_conv
