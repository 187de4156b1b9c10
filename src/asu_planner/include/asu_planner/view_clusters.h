// View clusters for the tour (issue #21): the views worth visiting, grouped by region, each
// cluster represented by its best view. From the NBV selector's per-position candidates (each
// safe, reachable, non-blacklisted position at its best view not taken yet):
//   1. keep the high-gain ones: gain >= gain_fraction x the best candidate's gain, and a score
//      F = G L of at least min_score (the selector's min_view_score);
//   2. regions: squares of region_cells x region_cells view positions (region_m rounded to whole
//      field cells: 2.4 m = 6 x 0.4 m), aligned to the world origin;
//   3. within a region, the kept positions connected through safe field positions of that
//      region (8-neighbours) form one cluster: a wall through a region splits it (a safe
//      position keeps view_clearance_m from obstacles, so positions on the two sides of a wall
//      are never neighbours), a doorway inside it joins the two sides;
//   4. each cluster's representative is its member of highest gain (ties: the first in (y, x));
//      at most max_clusters clusters, those of the highest representative gain.
// Deterministic: clusters come sorted by (region y, region x, first member (y, x)).
#pragma once

#include <cstdint>
#include <vector>

#include "asu_core/status.h"
#include "asu_planner/nbv_selector.h"
#include "asu_planner/view_scoring_field.h"
#include "asu_planner/view_tour.h"

namespace asu::planner {

struct TourConfig {
  double region_m = 2.4;       // region squares (rounded to whole field cells, at least one)
  double gain_fraction = 0.8;  // keep views with gain >= this share of the best candidate's
  int max_clusters = 24;       // the tour's nodes at most (highest representative gain)
  TourOptions solver;          // view_tour.h: seed, random starts, kicks
  Status validate() const;     // names the field
};

struct ViewCluster {
  int region_x = 0, region_y = 0;   // region index (world-aligned squares)
  ViewCandidate best;               // the representative: highest gain
  std::vector<ViewCandidate> members;  // (y, x) order; best among them
  double total_gain = 0.0;          // members' gains summed
  // The warm-start identity of a cluster across replannings: its region.
  std::int64_t key() const {
    return (static_cast<std::int64_t>(region_y) << 32) ^ static_cast<std::uint32_t>(region_x);
  }
};

// Region size in field cells for a config and field cell.
int RegionCells(double region_m, double field_cell_m);

// candidates: NbvSelector::select's per_position output.
std::vector<ViewCluster> ClusterViews(const std::vector<ViewCandidate>& candidates,
                                      const ViewScoringField& field, const TourConfig& config,
                                      double min_score);

// The member of a cluster with the highest score F (ties: the first in (y, x)): the target
// when the cluster comes first in the tour.
const ViewCandidate& BestScoringMember(const ViewCluster& cluster);

}  // namespace asu::planner
