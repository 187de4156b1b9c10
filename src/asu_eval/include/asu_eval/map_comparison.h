// How alike two occupancy maps are at map resolution: each voxel known in either map is classed
// (occupied, free, unknown) in both; the agreement is the fraction classed alike. Voxels unknown
// in both are not counted (they would swamp the figure). Pruned leaves count for all their
// voxels. Used by the tests and the benchmark (fast inserter vs OcTree::insertPointCloud).
#pragma once

#include <cstddef>

#include <octomap/OcTree.h>

namespace asu::occupancy {

struct MapAgreement {
  std::size_t compared = 0;  // voxels known in at least one map
  std::size_t agreeing = 0;
  std::size_t known_only_in_a = 0;
  std::size_t known_only_in_b = 0;
  std::size_t occupied_vs_free = 0;  // known in both, classed differently
  double fraction() const { return compared ? static_cast<double>(agreeing) / compared : 1.0; }
};

MapAgreement CompareMaps(const octomap::OcTree& a, const octomap::OcTree& b);

// Largest |log-odds difference| over voxels known in both maps; +inf when a voxel is known in
// only one. Both trees must have the same resolution.
double MaxLogOddsDifference(const octomap::OcTree& a, const octomap::OcTree& b);

}  // namespace asu::occupancy
