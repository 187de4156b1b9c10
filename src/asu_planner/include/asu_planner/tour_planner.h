// The global view tour (issue #21; FUEL, TARE and RACER order their viewpoint clusters so):
// the view clusters (view_clusters.h) are visited in the order of an open asymmetric TSP path
// from the robot (view_tour.h) over travel distances on the 2-D map, re-solved at every
// replanning, and the target is the best-scoring view of the first cluster.
//
// Costs: robot -> cluster i is the robot's travel distance to i's representative
// (TravelDistanceMap); i -> j is the lattice Dijkstra distance from i's representative to j's
// (travel_distance.h), one Dijkstra per representative, cached per representative cell while
// the 2-D map stays the same (safety_version). Only the robot's row is asymmetric; the solver
// takes any matrix.
//
// Incremental: the previous tour's order of regions is the warm start. Clusters of regions the
// previous tour visited keep that order, clusters of new regions are put in by cheapest
// insertion; the solver improves the warm start as well as its own starts and keeps the best,
// so a stable field gives a stable tour (the warm start is already a local optimum).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "asu_planner/safety_map.h"
#include "asu_planner/travel_distance.h"
#include "asu_planner/view_clusters.h"
#include "asu_planner/view_tour.h"

namespace asu::planner {

struct TourPlan {
  std::vector<int> order;     // indices into the clusters passed to plan(), in visiting order
  double length_m = 0.0;      // the finite arcs of the tour from the robot
  int unreachable_arcs = 0;   // arcs without a path on the lattice
  std::size_t dijkstra_runs = 0;  // rows computed (the rest came from the cache)
  bool warm_started = false;
};

class TourPlanner {
 public:
  explicit TourPlanner(const TourConfig& config) : config_(config) {}
  // travel: distances from the robot on the current 2-D map (its lattice is the lattice the
  // rows are computed on); safety_version: changes whenever the 2-D map does.
  TourPlan plan(const std::vector<ViewCluster>& clusters, const SafetyMap& safety,
                std::uint64_t safety_version, const TravelDistanceMap& travel);
  // The cost matrix of the last plan() (row/column 0 the robot).
  const TourCostMatrix& costs() const { return costs_; }
  const std::vector<std::int64_t>& previousOrder() const { return previous_keys_; }
  void reset();

 private:
  const std::vector<float>& row(int start_cell, const SafetyMap& safety, const LatticeGrid& lattice,
                                std::size_t* runs);
  TourConfig config_;
  TourCostMatrix costs_;
  std::vector<std::int64_t> previous_keys_;  // regions in the last tour's order
  std::uint64_t cache_version_ = 0;
  bool cache_valid_ = false;
  std::vector<std::uint8_t> traversable_;
  std::unordered_map<int, std::vector<float>> rows_;  // start lattice cell -> distances
};

}  // namespace asu::planner
