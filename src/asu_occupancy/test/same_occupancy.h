// Round-trip check of the tests: two trees class every leaf of either alike. (The per-voxel
// agreement figures of the benchmark live in asu_eval's map_comparison.h.)
#pragma once

#include <octomap/OcTree.h>

namespace asu::occupancy::test {

// Every leaf of a is found in b at its depth (or inside a larger leaf of b) with the same
// occupied/free class, and the other way round.
inline bool SameOccupancy(const octomap::OcTree& a, const octomap::OcTree& b) {
  const auto covered = [](const octomap::OcTree& x, const octomap::OcTree& y) {
    for (auto it = x.begin_leafs(), end = x.end_leafs(); it != end; ++it) {
      const octomap::OcTreeNode* n = y.search(it.getKey(), it.getDepth());
      if (!n || y.isNodeOccupied(n) != x.isNodeOccupied(*it)) return false;
    }
    return true;
  };
  return covered(a, b) && covered(b, a);
}

}  // namespace asu::occupancy::test
