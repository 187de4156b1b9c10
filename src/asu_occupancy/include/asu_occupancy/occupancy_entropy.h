// Occupancy probability and binary entropy of a voxel (paper eq. 3-5):
//   H = -p log p - (1 - p) log(1 - p),  p = exp(L) / (1 + exp(L)),
// in nats, with L the voxel's clamped log-odds sum (OctoMap's node value). The paper prints
// sigma^2(v) in the exponent; a square would make every observed voxel, free ones included,
// look occupied (p >= 0.5), so we use L itself as OctoMap does. Unknown voxels have p = 0.5 and
// H = ln 2.
//
// The map total is kept incrementally (one delta per changed voxel) in fixed point, so that it
// equals a full traversal bit for bit however many frames were added.
#pragma once

#include <cstddef>
#include <cstdint>

#include <octomap/OcTree.h>

#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

double OccupancyProbability(float log_odds);  // NaN (unknown) -> 0.5
double BinaryEntropyNats(float log_odds);     // NaN (unknown) -> ln 2

// Expected geometric information gain of one more observation of a voxel (paper eq. 3-5), in
// nats: with p = OccupancyProbability(L), L_hit = clamp(L + hit), L_miss = clamp(L + miss),
//   gain(L) = max(0, H(L) - [p * H(L_hit) + (1 - p) * H(L_miss)]).
// The clamp is the map's (float arithmetic, as OccupancyMap's updates), so a voxel at a clamping
// bound, which one more observation mostly cannot move, gains (about) nothing. NaN (unknown) is
// L = 0. Not a true mutual information (p weights the hit, whatever the sensor's likelihoods),
// hence the max; it is not monotone in |L| (0.0512 nats unknown, 0.108 after one hit, 0.035
// after one miss with 0.7 / 0.4).
double ExpectedGainNats(float log_odds, float hit_log_odds, float miss_log_odds, float clamp_min,
                        float clamp_max);
// ExpectedGainNats of an unknown voxel under the config's sensor model and clamping.
double UnknownVoxelGainNats(const OccupancyConfig& config);

// A voxel's entropy in units of 2^-32 nats (H <= ln 2 < 1, so 2^32 voxels fit in an int64).
std::int64_t QuantizedEntropy(float log_odds);
constexpr double kEntropyQuantumNats = 1.0 / 4294967296.0;

struct EntropyTotals {
  std::size_t known_voxels = 0;
  std::int64_t total_quanta = 0;
  double totalNats() const { return total_quanta * kEntropyQuantumNats; }
  double meanNats() const { return known_voxels ? totalNats() / known_voxels : 0.0; }
};

// The totals by a full traversal of the tree's leaves (a pruned leaf counts for all its voxels);
// for tests and checks.
EntropyTotals EntropyByTraversal(const octomap::OcTree& tree);

}  // namespace asu::occupancy
