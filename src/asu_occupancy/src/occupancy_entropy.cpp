#include "asu_occupancy/occupancy_entropy.h"

#include <algorithm>
#include <cmath>

#include <octomap/octomap_utils.h>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {

double OccupancyProbability(float log_odds) {
  if (std::isnan(log_odds)) return 0.5;
  return 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds)));
}

double BinaryEntropyNats(float log_odds) {
  if (std::isnan(log_odds)) return std::log(2.0);
  // With a = |L|: H = log(1 + e^-a) + a * e^-a / (1 + e^-a), the formula above rewritten so
  // that it stays accurate for large |L|.
  const double a = std::fabs(static_cast<double>(log_odds));
  const double e = std::exp(-a);
  return std::log1p(e) + a * e / (1.0 + e);
}

double ExpectedGainNats(float log_odds, float hit_log_odds, float miss_log_odds, float clamp_min,
                        float clamp_max) {
  const float l = std::isnan(log_odds) ? 0.0f : log_odds;
  // The same float steps as OccupancyMap::stage (OctoMap's updateNodeLogOdds).
  const auto clamped = [&](float v) {
    return v < clamp_min ? clamp_min : (v > clamp_max ? clamp_max : v);
  };
  const float l_hit = clamped(l + hit_log_odds);
  const float l_miss = clamped(l + miss_log_odds);
  const double p = OccupancyProbability(l);
  const double expected_after =
      p * BinaryEntropyNats(l_hit) + (1.0 - p) * BinaryEntropyNats(l_miss);
  return std::max(0.0, BinaryEntropyNats(l) - expected_after);
}

double UnknownVoxelGainNats(const OccupancyConfig& config) {
  return ExpectedGainNats(
      std::nanf(""), octomap::logodds(config.prob_hit), octomap::logodds(config.prob_miss),
      octomap::logodds(config.clamping_min_prob), octomap::logodds(config.clamping_max_prob));
}

std::int64_t QuantizedEntropy(float log_odds) {
  return std::llround(BinaryEntropyNats(log_odds) / kEntropyQuantumNats);
}

EntropyTotals EntropyByTraversal(const octomap::OcTree& tree) {
  EntropyTotals totals;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const int levels_below = kTreeDepth - static_cast<int>(it.getDepth());
    const std::size_t voxels = std::size_t(1) << (3 * levels_below);
    totals.known_voxels += voxels;
    totals.total_quanta += static_cast<std::int64_t>(voxels) * QuantizedEntropy(it->getLogOdds());
  }
  return totals;
}

}  // namespace asu::occupancy
