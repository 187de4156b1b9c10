#include "asu_planner/tour_planner.h"

#include <algorithm>
#include <limits>

namespace asu::planner {

void TourPlanner::reset() {
  previous_keys_.clear();
  rows_.clear();
  traversable_.clear();
  cache_valid_ = false;
}

const std::vector<float>& TourPlanner::row(int start_cell, const SafetyMap& safety,
                                           const LatticeGrid& lattice, std::size_t* runs) {
  auto it = rows_.find(start_cell);
  if (it != rows_.end()) return it->second;
  if (traversable_.empty()) traversable_ = TraversableCells(safety, lattice);
  std::vector<double> distance;
  std::vector<int> parent;
  LatticeDijkstra(lattice, traversable_, start_cell, -1, &distance, &parent);
  ++*runs;
  std::vector<float>& out = rows_[start_cell];
  out.assign(distance.begin(), distance.end());
  return out;
}

TourPlan TourPlanner::plan(const std::vector<ViewCluster>& clusters, const SafetyMap& safety,
                           std::uint64_t safety_version, const TravelDistanceMap& travel) {
  TourPlan result;
  const int n = static_cast<int>(clusters.size());
  costs_ = TourCostMatrix(n);
  if (n == 0) {
    previous_keys_.clear();
    return result;
  }
  const LatticeGrid& lattice = travel.lattice();
  if (!cache_valid_ || safety_version != cache_version_) {
    rows_.clear();
    traversable_.clear();
    cache_valid_ = true;
    cache_version_ = safety_version;
  }
  std::vector<int> cells(n, -1);
  for (int i = 0; i < n; ++i) {
    int cell;
    if (lattice.cellOf(clusters[i].best.x_m, clusters[i].best.y_m, &cell)) cells[i] = cell;
    costs_.set(0, i + 1, travel.distanceM(clusters[i].best.x_m, clusters[i].best.y_m));
  }
  for (int i = 0; i < n; ++i) {
    if (cells[i] < 0) continue;  // every arc from it stays +inf
    const std::vector<float>& r = row(cells[i], safety, lattice, &result.dijkstra_runs);
    for (int j = 0; j < n; ++j) {
      if (j != i && cells[j] >= 0) costs_.set(i + 1, j + 1, r[cells[j]]);
    }
  }
  // Warm start: the previous order of regions, new ones by cheapest insertion.
  std::unordered_map<std::int64_t, int> rank;
  for (std::size_t r = 0; r < previous_keys_.size(); ++r) rank.emplace(previous_keys_[r], r);
  std::vector<int> warm, fresh;
  for (int i = 0; i < n; ++i) (rank.count(clusters[i].key()) ? warm : fresh).push_back(i + 1);
  std::stable_sort(warm.begin(), warm.end(), [&](int a, int b) {
    return rank[clusters[a - 1].key()] < rank[clusters[b - 1].key()];
  });
  result.warm_started = !warm.empty();
  for (int v : fresh) {
    std::size_t best_at = 0;
    TourCost best_delta;
    for (std::size_t at = 0; at <= warm.size(); ++at) {
      const int prev = at == 0 ? 0 : warm[at - 1];
      TourCost delta = costs_.arc(prev, v);
      if (at < warm.size()) delta = delta + costs_.arc(v, warm[at]) - costs_.arc(prev, warm[at]);
      if (at == 0 || delta < best_delta) best_at = at, best_delta = delta;
    }
    warm.insert(warm.begin() + best_at, v);
  }
  const TourResult tour = SolveOpenTour(costs_, config_.solver, &warm);
  previous_keys_.clear();
  for (int v : tour.order) {
    result.order.push_back(v - 1);
    previous_keys_.push_back(clusters[v - 1].key());
  }
  result.length_m = tour.cost.length;
  result.unreachable_arcs = tour.cost.unreachable;
  return result;
}

}  // namespace asu::planner
