#include "asu_planner/nbv_selector.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace asu::planner {
namespace {

Status Bad(const std::string& field, const std::string& why) {
  return Status::Error("NbvConfig." + field + " " + why);
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

ViewCandidate MakeCandidate(const ViewScoringField& field, const PositionIndex& p, int bin,
                            double score, double travel_distance_m) {
  ViewCandidate c;
  c.position = p;
  c.bin = bin;
  const Eigen::Vector2d xy = field.centerOf(p);
  c.x_m = xy.x();
  c.y_m = xy.y();
  c.azimuth_rad = field.azimuthOfBin(bin);
  c.gain = field.gain(p, bin);
  c.score = score;
  c.travel_distance_m = travel_distance_m;
  return c;
}

}  // namespace

Status NbvConfig::validate() const {
  if (!std::isfinite(min_view_score)) return Bad("min_view_score", "must be finite");
  if (!std::isfinite(min_frontier_voxels) || min_frontier_voxels < 0.0) {
    return Bad("min_frontier_voxels", "must be >= 0");
  }
  if (!(min_frontier_fraction >= 0.0 && min_frontier_fraction <= 1.0)) {
    return Bad("min_frontier_fraction", "must be in [0, 1]");
  }
  if (!std::isfinite(blacklist_radius_m) || blacklist_radius_m < 0.0) {
    return Bad("blacklist_radius_m", "must be >= 0 m");
  }
  if (!std::isfinite(min_goal_distance_m) || min_goal_distance_m < 0.0) {
    return Bad("min_goal_distance_m", "must be >= 0 m");
  }
  return Status::Ok();
}

NbvSelector::NbvSelector(const NbvConfig& config) : config_(config) {}

void NbvSelector::blacklist(const Eigen::Vector2d& xy_m) { blacklist_.push_back(xy_m); }

bool NbvSelector::isBlacklisted(const Eigen::Vector2d& xy_m) const {
  for (const Eigen::Vector2d& b : blacklist_) {
    if ((xy_m - b).norm() <= config_.blacklist_radius_m) return true;
  }
  return false;
}

void NbvSelector::excludeView(const PositionIndex& position, int bin) {
  if (!isExcluded(position, bin)) excluded_.emplace_back(position, bin);
}

bool NbvSelector::isExcluded(const PositionIndex& position, int bin) const {
  for (const auto& [p, b] : excluded_) {
    if (p == position && b == bin) return true;
  }
  return false;
}

NbvResult NbvSelector::select(const ViewScoringField& field, const TravelDistanceMap& travel,
                              const Eigen::Vector2d& robot_xy_m) const {
  NbvResult result;
  const std::vector<PositionIndex> positions = field.positions();  // sorted (y, x)
  if (positions.empty()) {
    result.reason = "no safe view";
    return result;
  }
  const int bins = field.config().azimuth_bins;
  const bool field_strategy = config_.strategy == NbvStrategy::kField;
  std::size_t too_close = 0;
  // Candidates are visited in (y, x, bin) order and only a strictly better one replaces the
  // best, so ties go to the first in that order: deterministic, whatever the field's storage.
  std::optional<ViewCandidate> best;
  double best_frontier = -std::numeric_limits<double>::infinity();  // nearest_frontier: best V
  struct FrontierView {
    PositionIndex position;
    int bin;
    double v, s, d;
  };
  std::vector<FrontierView> frontier_views;  // nearest_frontier: each position's best bin
  for (const PositionIndex& p : positions) {
    const Eigen::Vector2d xy = field.centerOf(p);
    if (isBlacklisted(xy)) {
      result.views_blacklisted += bins;
      continue;
    }
    const double d = travel.distanceM(xy.x(), xy.y());
    if (!std::isfinite(d)) {
      result.views_unreachable += bins;
      continue;
    }
    if (config_.min_goal_distance_m > 0.0 &&
        (xy - robot_xy_m).norm() < config_.min_goal_distance_m) {
      too_close += bins;
      continue;
    }
    result.views_considered += bins;
    if (field_strategy) {
      for (int b = 0; b < bins; ++b) {
        if (!excluded_.empty() && isExcluded(p, b)) continue;
        const double s = field.score(field.gain(p, b), d);
        if (!best || s > best->score || (s == best->score && d < best->travel_distance_m)) {
          best = MakeCandidate(field, p, b, s, d);
        }
      }
      continue;
    }
    // nearest_frontier: this position's bin with most frontier voxels (ties: higher score).
    int bin = 0;
    double v = -1.0, s = 0.0;
    for (int b = 0; b < bins; ++b) {
      if (!excluded_.empty() && isExcluded(p, b)) continue;
      const double vb = field.frontierVisibility(p, b);
      const double sb = field.score(field.gain(p, b), d);
      if (vb > v || (vb == v && sb > s)) bin = b, v = vb, s = sb;
    }
    best_frontier = std::max(best_frontier, v);
    frontier_views.push_back({p, bin, v, s, d});
  }
  // The nearest view onto a frontier worth the trip: at least min_frontier_voxels and
  // min_frontier_fraction of the best one's (scraps the camera cannot clear, such as frontier
  // voxels under furniture, would otherwise hold the robot in place, view after view).
  const double frontier_needed =
      std::max(config_.min_frontier_voxels, config_.min_frontier_fraction * best_frontier);
  for (const FrontierView& f : frontier_views) {
    if (f.v < frontier_needed) continue;
    if (!best || f.d < best->travel_distance_m ||
        (f.d == best->travel_distance_m && f.s > best->score)) {
      best = MakeCandidate(field, f.position, f.bin, f.s, f.d);
    }
  }

  if (result.views_considered == 0) {
    if (result.views_blacklisted == 0 && too_close == 0) {
      result.reason = "no reachable view";
    } else {
      result.reason = "no reachable view left: " + std::to_string(result.views_unreachable) +
                      " unreachable, " + std::to_string(result.views_blacklisted) +
                      " blacklisted, " + std::to_string(too_close) +
                      " nearer than min_goal_distance_m";
    }
    return result;
  }
  if (field_strategy && !best) {
    result.reason = "every reachable view has been taken already";
    return result;
  }
  if (field_strategy && best->score < config_.min_view_score) {
    result.reason = "no view with score >= min_view_score " + Number(config_.min_view_score) +
                    " (best " + Number(best->score) + ")";
    best.reset();
  }
  if (!field_strategy && !best) {
    result.reason = "no reachable view with frontier visibility >= min_frontier_voxels " +
                    Number(config_.min_frontier_voxels) + " (best " + Number(best_frontier) + ")";
  }
  result.best = best;
  return result;
}

}  // namespace asu::planner
