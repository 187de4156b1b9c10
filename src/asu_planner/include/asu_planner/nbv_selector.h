// Next best view: NBV = argmax over safe views of F (view_scoring_field.h), among views whose
// position the robot can reach (TravelDistanceMap) and that are not blacklisted.
//
// The nearest_frontier baseline is classic frontier exploration (Yamauchi 1997) on the 2-D map:
// frontier cells are known free cells with an unknown 4-neighbour (beyond the grid is unknown).
// A view sees those within frontier_reach_m of its position, inside its horizontal field of view,
// with no obstacle cell on the line between, except the ones a view the robot has reached saw
// (the camera looked at them from close by and they stayed frontier: out of its sight, as under
// furniture). The baseline takes the reachable view nearest to the robot that sees at least
// min_frontier_cells of them, at the azimuth that sees the most; none left: explored.
// The field's frontier visibility V is no measure of this: it counts the 3-D map's frontier
// voxels in the cells a ray crosses, and near the robot nearly all of them lie just outside the
// camera's vertical field of view (the floor, and the space above 2 m, within 2 m of every pose
// it scanned from) or, while far pixels cleared nothing, behind pixels without a depth return:
// the nearest view "onto a frontier" stayed next to the robot and saw nothing new.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_planner/safety_map.h"
#include "asu_planner/travel_distance.h"
#include "asu_planner/view_scoring_field.h"

namespace asu::planner {

enum class NbvStrategy { kField, kNearestFrontier };

struct NbvConfig {
  NbvStrategy strategy = NbvStrategy::kField;
  double min_view_score = 1.0;       // F below this is "no view with positive score"
  int min_frontier_cells = 10;       // nearest_frontier: frontier cells a view must see
  double frontier_reach_m = 2.5;     // nearest_frontier: a view sees frontier cells this close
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
  // The largest gain (V + I, before the movement term) of the views considered that have not
  // been taken: what the best view left anywhere the robot can reach is worth, whatever the
  // strategy chose (the exploration planner's diminishing-gain stop reads it).
  double max_gain = 0.0;
  // Why there is no best view (empty when there is one).
  std::string reason;
};

class NbvSelector {
 public:
  explicit NbvSelector(const NbvConfig& config);
  // safety: the 2-D map the frontier cells come from (nearest_frontier needs it; the field
  // strategy ignores it). per_position (field strategy): also every position considered, at its
  // best view not taken yet (the highest gain, ties: the lower bin; score with its travel
  // distance), in (y, x) order: what the tour clusters (view_clusters.h).
  NbvResult select(const ViewScoringField& field, const TravelDistanceMap& travel,
                   const Eigen::Vector2d& robot_xy_m, const SafetyMap* safety = nullptr,
                   std::vector<ViewCandidate>* per_position = nullptr) const;
  void blacklist(const Eigen::Vector2d& xy_m);
  // Excludes one view (position and bin) from later selections: a view the robot has reached
  // was taken; choosing it again would repeat the same observation (and could loop forever
  // where the model of what a view sees is more optimistic than the camera).
  void excludeView(const PositionIndex& position, int bin);
  std::size_t numExcludedViews() const { return excluded_.size(); }
  bool isExcluded(const PositionIndex& position, int bin) const;
  void clearBlacklist() { blacklist_.clear(); }
  const std::vector<Eigen::Vector2d>& blacklisted() const { return blacklist_; }
  const NbvConfig& config() const { return config_; }

 private:
  bool isBlacklisted(const Eigen::Vector2d& xy_m) const;
  NbvResult selectNearestFrontier(const ViewScoringField& field, const SafetyMap* safety,
                                  std::vector<ViewCandidate> candidates, NbvResult result) const;
  NbvConfig config_;
  std::vector<Eigen::Vector2d> blacklist_;
  std::vector<std::pair<PositionIndex, int>> excluded_;
};

}  // namespace asu::planner
