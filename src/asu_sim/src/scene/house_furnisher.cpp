// RoomFurnisher: candidate poses and the checks that accept one (see house_furnisher.h).
#include "house_furnisher.h"

#include <algorithm>
#include <cmath>

#include "house_library.h"

namespace asu::sim::house {

namespace {

constexpr double kWallGapM = 0.03;       // between a piece's back and the wall
constexpr double kInsideMarginM = 0.02;  // footprints stay this far inside the wall faces
constexpr double kFurnitureGapM = 0.05;  // between two pieces
constexpr double kMinReachableFraction = 0.85;
constexpr int kWallAttempts = 30;
constexpr int kFreeAttempts = 40;

Pose2d Compose(const Pose2d& a, const Eigen::Vector2d& offset, double yaw_offset_rad) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * offset.x() - s * offset.y(), a.y_m + s * offset.x() + c * offset.y(),
          WrapAngle(a.yaw_rad + yaw_offset_rad)};
}

}  // namespace

RoomFurnisher::RoomFurnisher(const LayoutRoom& room, std::vector<Footprint> keep_out,
                             std::vector<Eigen::Vector2d> anchors, FreeSpaceGrid grid,
                             double nav_radius_m, Rng* rng)
    : room_(room),
      keep_out_(std::move(keep_out)),
      anchors_(std::move(anchors)),
      grid_(std::move(grid)),
      nav_radius_m_(nav_radius_m),
      rng_(rng) {}

std::optional<Pose2d> RoomFurnisher::onWall(const FurnitureModel& m, int side,
                                            std::optional<double> along_m) {
  const Eigen::AlignedBox2d& in = room_.interior_m;
  const int along_axis = side % 2 == 0 ? 0 : 1, across_axis = 1 - along_axis;
  const double lo = in.min()[along_axis] + m.half_m.x() + kInsideMarginM;
  const double hi = in.max()[along_axis] - m.half_m.x() - kInsideMarginM;
  if (lo > hi) return std::nullopt;
  const double along = along_m ? std::clamp(*along_m, lo, hi) : Uniform(rng_, lo, hi);
  const double depth = m.half_m.y() + kWallGapM;
  Eigen::Vector2d c;
  c[along_axis] = along;
  c[across_axis] = side <= 1 ? (side == 0 ? in.min().y() + depth : in.max().x() - depth)
                             : (side == 2 ? in.max().y() - depth : in.min().x() + depth);
  // The yaw turns the model's front (+y) onto the wall's inward normal.
  const double yaws[4] = {0.0, M_PI / 2, M_PI, -M_PI / 2};
  const Pose2d pose{c.x(), c.y(), yaws[side]};
  if (!place(m, pose)) return std::nullopt;
  return pose;
}

std::optional<Pose2d> RoomFurnisher::onAnyWall(const FurnitureModel& m) {
  const Eigen::Vector2d size = room_.interior_m.sizes();
  for (int i = 0; i < kWallAttempts; ++i) {
    const double u = Uniform(rng_, 0.0, size.x() + size.y());
    const int side = (u < size.x() ? 0 : 1) + 2 * UniformInt(rng_, 0, 1);
    if (auto pose = onWall(m, side, std::nullopt)) return pose;
  }
  return std::nullopt;
}

std::optional<Pose2d> RoomFurnisher::anywhere(const FurnitureModel& m, bool free_yaw) {
  const double reach = m.half_m.norm() + kInsideMarginM;
  const Eigen::AlignedBox2d& in = room_.interior_m;
  for (int i = 0; i < kFreeAttempts; ++i) {
    const Pose2d pose{
        Uniform(rng_, in.min().x() + reach, std::max(in.min().x() + reach, in.max().x() - reach)),
        Uniform(rng_, in.min().y() + reach, std::max(in.min().y() + reach, in.max().y() - reach)),
        free_yaw ? Uniform(rng_, -M_PI, M_PI) : UniformInt(rng_, -1, 2) * 0.5 * M_PI};
    if (place(m, pose)) return pose;
  }
  return std::nullopt;
}

std::optional<Pose2d> RoomFurnisher::beside(const FurnitureModel& m, const Pose2d& anchor,
                                            const Eigen::Vector2d& offset, double yaw_offset_rad) {
  const Pose2d pose = Compose(anchor, offset, yaw_offset_rad);
  if (!place(m, pose)) return std::nullopt;
  return pose;
}

std::optional<Pose2d> RoomFurnisher::facing(const FurnitureModel& m, const Pose2d& anchor,
                                            const Eigen::Vector2d& anchor_half_m,
                                            const Eigen::Vector2d& dir, double shift_m,
                                            double gap_m, double max_turn_rad) {
  const double turn = Uniform(rng_, -max_turn_rad, max_turn_rad);
  // The model's front (+y) turned by yaw is (-sin yaw, cos yaw); it must point along -dir.
  const double yaw = std::atan2(dir.x(), -dir.y());
  // Half extents along dir of the turned piece and of the anchor keep the gap exact.
  const double own =
      std::abs(std::cos(turn)) * m.half_m.y() + std::abs(std::sin(turn)) * m.half_m.x();
  const double other =
      std::abs(dir.x()) * anchor_half_m.x() + std::abs(dir.y()) * anchor_half_m.y();
  const Eigen::Vector2d offset =
      dir * (other + gap_m + own) + Eigen::Vector2d(-dir.y(), dir.x()) * shift_m;
  return beside(m, anchor, offset, yaw + turn);
}

void RoomFurnisher::restore(const Checkpoint& c) {
  grid_ = c.grid;
  placed_.resize(c.count);
  objects_.resize(c.count);
}

int RoomFurnisher::sideOf(const Pose2d& pose) {
  const int quarter = static_cast<int>(std::lround(pose.yaw_rad / (0.5 * M_PI)));
  return ((quarter % 4) + 4) % 4;
}

bool RoomFurnisher::fits(const Footprint& f) const {
  const Eigen::Vector2d lo =
      room_.interior_m.min() + Eigen::Vector2d::Constant(kInsideMarginM - 1e-9);
  const Eigen::Vector2d hi =
      room_.interior_m.max() - Eigen::Vector2d::Constant(kInsideMarginM - 1e-9);
  for (const Eigen::Vector2d& c : FootprintCorners(f)) {
    if ((c.array() < lo.array()).any() || (c.array() > hi.array()).any()) return false;
  }
  for (const Footprint& o : placed_) {
    if (FootprintsOverlap(f, o, kFurnitureGapM)) return false;
  }
  for (const Footprint& o : keep_out_) {
    if (FootprintsOverlap(f, o, kInsideMarginM)) return false;
  }
  return true;
}

bool RoomFurnisher::navigable(const FreeSpaceGrid& g) const {
  const FreeComponents comp = LabelFreeComponents(g);
  int label = -1;
  for (const Eigen::Vector2d& a : anchors_) {
    int ix, iy;
    if (!g.cellOf(a, &ix, &iy)) return false;
    const int l = comp.label[static_cast<std::size_t>(iy) * g.width + ix];
    if (l < 0 || (label >= 0 && l != label)) return false;
    label = l;
  }
  long total = 0, largest = 0;
  for (std::size_t i = 0; i < comp.size.size(); ++i) {
    total += comp.size[i];
    if (comp.size[i] > largest) {
      largest = comp.size[i];
      if (anchors_.empty()) label = static_cast<int>(i);
    }
  }
  return label >= 0 && comp.size[label] >= kMinReachableFraction * total;
}

bool RoomFurnisher::place(const FurnitureModel& m, const Pose2d& pose) {
  const Footprint f = FootprintAt(m, pose);
  if (!fits(f)) return false;
  SceneObject object = InstantiateModel(m, pose);
  // "lib:<model>" for library pieces; GenerateHouse names every object in the end.
  if (!LibraryModelName(m).empty()) object.name = m.kind;
  FreeSpaceGrid g = grid_;
  for (const Part& p : object.parts) {
    MarkPartOccupied(p, nav_radius_m_, kRobotHeightM, &g);
  }
  if (!navigable(g)) return false;
  grid_ = std::move(g);
  placed_.push_back(f);
  objects_.push_back(std::move(object));
  return true;
}

}  // namespace asu::sim::house
