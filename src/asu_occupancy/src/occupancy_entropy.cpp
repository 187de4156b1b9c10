#include "asu_occupancy/occupancy_entropy.h"

#include <cmath>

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
