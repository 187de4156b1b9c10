#include "asu_eval/map_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

// Calls f(key, node) for every voxel at map resolution of every leaf of the tree.
template <typename F>
void ForEachVoxel(const octomap::OcTree& tree, F f) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const int side = 1 << (kTreeDepth - static_cast<int>(it.getDepth()));
    if (side == 1) {
      f(it.getKey(), *it);
      continue;
    }
    // A pruned leaf: its voxels from its lower corner.
    const double half = 0.5 * it.getSize();
    const octomap::point3d c = it.getCoordinate();
    const octomap::OcTreeKey first = tree.coordToKey(c.x() - half + 0.5 * tree.getResolution(),
                                                     c.y() - half + 0.5 * tree.getResolution(),
                                                     c.z() - half + 0.5 * tree.getResolution());
    for (int z = 0; z < side; ++z) {
      for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
          f(octomap::OcTreeKey(first[0] + x, first[1] + y, first[2] + z), *it);
        }
      }
    }
  }
}

}  // namespace

MapAgreement CompareMaps(const octomap::OcTree& a, const octomap::OcTree& b) {
  MapAgreement m;
  ForEachVoxel(a, [&](const octomap::OcTreeKey& key, const octomap::OcTreeNode& na) {
    ++m.compared;
    const octomap::OcTreeNode* nb = b.search(key);
    if (!nb) {
      ++m.known_only_in_a;
    } else if (a.isNodeOccupied(na) == b.isNodeOccupied(nb)) {
      ++m.agreeing;
    } else {
      ++m.occupied_vs_free;
    }
  });
  ForEachVoxel(b, [&](const octomap::OcTreeKey& key, const octomap::OcTreeNode&) {
    if (!a.search(key)) {
      ++m.compared;
      ++m.known_only_in_b;
    }
  });
  return m;
}

double MaxLogOddsDifference(const octomap::OcTree& a, const octomap::OcTree& b) {
  double worst = 0.0;
  const auto one_way = [&worst](const octomap::OcTree& x, const octomap::OcTree& y) {
    ForEachVoxel(x, [&](const octomap::OcTreeKey& key, const octomap::OcTreeNode& nx) {
      const octomap::OcTreeNode* ny = y.search(key);
      worst =
          ny ? std::max(worst, static_cast<double>(std::fabs(nx.getLogOdds() - ny->getLogOdds())))
             : std::numeric_limits<double>::infinity();
    });
  };
  one_way(a, b);
  one_way(b, a);
  return worst;
}

}  // namespace asu::occupancy
