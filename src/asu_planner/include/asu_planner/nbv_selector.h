// Next best view: NBV = argmax over safe views of F (view_scoring_field.h), among views whose
// position the robot can reach (TravelDistanceMap) and that are not blacklisted. The
// nearest_frontier baseline instead takes the reachable safe view with frontier visibility
// V >= max(min_frontier_voxels, min_frontier_fraction x the best V) nearest to the robot (classic
// frontier exploration, Yamauchi 1997, which also ignores frontier regions too small to matter),
// the azimuth with most frontier voxels at that position.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_planner/travel_distance.h"
#include "asu_planner/view_scoring_field.h"

namespace asu::planner {

enum class NbvStrategy { kField, kNearestFrontier };

struct NbvConfig {
  NbvStrategy strategy = NbvStrategy::kField;
  double min_view_score = 1.0;       // F below this is "no view with positive score"
  double min_frontier_voxels = 4.0;  // nearest_frontier: V at least this
  double min_frontier_fraction = 0.1;  // nearest_frontier: and at least this share of the best V
  double blacklist_radius_m = 0.6;   // a blacklisted target removes views this close
  double min_goal_distance_m = 0.0;  // views nearer than this to the robot are skipped (0 = none)
  Status validate() const;
};

struct ViewCandidate {
  PositionIndex position;
  int bin = 0;
  double x_m = 0.0, y_m = 0.0, azimuth_rad = 0.0;
  double gain = 0.0;
  double score = 0.0;
  double travel_distance_m = 0.0;
};

struct NbvResult {
  std::optional<ViewCandidate> best;
  std::size_t views_considered = 0;  // safe, reachable, not blacklisted
  std::size_t views_unreachable = 0;
  std::size_t views_blacklisted = 0;
  // Why there is no best view (empty when there is one).
  std::string reason;
};

class NbvSelector {
 public:
  explicit NbvSelector(const NbvConfig& config);
  NbvResult select(const ViewScoringField& field, const TravelDistanceMap& travel,
                   const Eigen::Vector2d& robot_xy_m) const;
  void blacklist(const Eigen::Vector2d& xy_m);
  // Excludes one view (position and bin) from later selections: a view the robot has reached
  // was taken; choosing it again would repeat the same observation (and could loop forever
  // where the model of what a view sees is more optimistic than the camera).
  void excludeView(const PositionIndex& position, int bin);
  std::size_t numExcludedViews() const { return excluded_.size(); }
  void clearBlacklist() { blacklist_.clear(); }
  const std::vector<Eigen::Vector2d>& blacklisted() const { return blacklist_; }
  const NbvConfig& config() const { return config_; }

 private:
  bool isBlacklisted(const Eigen::Vector2d& xy_m) const;
  bool isExcluded(const PositionIndex& position, int bin) const;
  NbvConfig config_;
  std::vector<Eigen::Vector2d> blacklist_;
  std::vector<std::pair<PositionIndex, int>> excluded_;
};

}  // namespace asu::planner
