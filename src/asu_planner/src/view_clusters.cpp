#include "asu_planner/view_clusters.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace asu::planner {
namespace {

Status Bad(const std::string& field, const std::string& why) {
  return Status::Error("TourConfig." + field + " " + why);
}

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

bool YxLess(const PositionIndex& a, const PositionIndex& b) {
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}

}  // namespace

Status TourConfig::validate() const {
  if (!(region_m > 0.0 && region_m <= 20.0)) return Bad("region_m", "must be in (0, 20] m");
  if (!(gain_fraction >= 0.0 && gain_fraction <= 1.0)) {
    return Bad("gain_fraction", "must be in [0, 1]");
  }
  if (max_clusters < 1 || max_clusters > 200) return Bad("max_clusters", "must be in [1, 200]");
  if (solver.restarts < 0 || solver.restarts > 100) {
    return Bad("solver.restarts", "must be in [0, 100]");
  }
  if (solver.kicks < 0 || solver.kicks > 1000) return Bad("solver.kicks", "must be in [0, 1000]");
  if (solver.max_passes < 1) return Bad("solver.max_passes", "must be >= 1");
  return Status::Ok();
}

int RegionCells(double region_m, double field_cell_m) {
  return std::max(1, static_cast<int>(std::lround(region_m / field_cell_m)));
}

std::vector<ViewCluster> ClusterViews(const std::vector<ViewCandidate>& candidates,
                                      const ViewScoringField& field, const TourConfig& config,
                                      double min_score) {
  std::vector<ViewCluster> clusters;
  double best_gain = 0.0;
  for (const ViewCandidate& c : candidates) best_gain = std::max(best_gain, c.gain);
  if (!(best_gain > 0.0)) return clusters;
  const double keep = config.gain_fraction * best_gain;
  std::vector<const ViewCandidate*> kept;
  std::unordered_map<PositionIndex, const ViewCandidate*, PositionIndexHash> by_position;
  for (const ViewCandidate& c : candidates) {
    if (c.gain > 0.0 && c.gain >= keep && c.score >= min_score) {
      kept.push_back(&c);
      by_position[c.position] = &c;
    }
  }
  const int k = RegionCells(config.region_m, field.config().cell_m);
  auto region_of = [k](const PositionIndex& p) {
    return std::make_pair(FloorDiv(p.x, k), FloorDiv(p.y, k));
  };
  // Regions in (y, x) order, members in (y, x) order within each.
  std::stable_sort(kept.begin(), kept.end(), [&](const ViewCandidate* a, const ViewCandidate* b) {
    const auto ra = region_of(a->position), rb = region_of(b->position);
    if (ra.second != rb.second) return ra.second < rb.second;
    if (ra.first != rb.first) return ra.first < rb.first;
    return YxLess(a->position, b->position);
  });
  // Flood fill through the region's safe positions from each kept position not yet reached.
  std::unordered_set<PositionIndex, PositionIndexHash> visited;
  for (const ViewCandidate* seed : kept) {
    if (visited.count(seed->position)) continue;
    const auto region = region_of(seed->position);
    ViewCluster cluster;
    cluster.region_x = region.first;
    cluster.region_y = region.second;
    std::deque<PositionIndex> queue{seed->position};
    visited.insert(seed->position);
    while (!queue.empty()) {
      const PositionIndex p = queue.front();
      queue.pop_front();
      if (auto it = by_position.find(p); it != by_position.end()) {
        cluster.members.push_back(*it->second);
      }
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const PositionIndex q{p.x + dx, p.y + dy};
          if ((dx == 0 && dy == 0) || visited.count(q) || region_of(q) != region ||
              !field.isSafe(q)) {
            continue;
          }
          visited.insert(q);
          queue.push_back(q);
        }
      }
    }
    std::sort(cluster.members.begin(), cluster.members.end(),
              [](const ViewCandidate& a, const ViewCandidate& b) {
                return YxLess(a.position, b.position);
              });
    cluster.best = cluster.members.front();
    for (const ViewCandidate& m : cluster.members) {
      cluster.total_gain += m.gain;
      if (m.gain > cluster.best.gain) cluster.best = m;
    }
    clusters.push_back(std::move(cluster));
  }
  if (static_cast<int>(clusters.size()) > config.max_clusters) {
    // The most valuable clusters, then back to the deterministic order.
    std::vector<std::size_t> index(clusters.size());
    for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
    std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) {
      return clusters[a].best.gain > clusters[b].best.gain;
    });
    index.resize(config.max_clusters);
    std::sort(index.begin(), index.end());
    std::vector<ViewCluster> top;
    for (std::size_t i : index) top.push_back(std::move(clusters[i]));
    clusters = std::move(top);
  }
  return clusters;
}

const ViewCandidate& BestScoringMember(const ViewCluster& cluster) {
  const ViewCandidate* best = &cluster.members.front();
  for (const ViewCandidate& m : cluster.members) {
    if (m.score > best->score) best = &m;
  }
  return *best;
}

}  // namespace asu::planner
