#include "asu_sim/mesh_decimation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>

namespace asu::sim {

namespace {

using CellKey = std::array<std::int64_t, 3>;

CellKey KeyOf(const Eigen::Vector3f& v, double cell_m) {
  CellKey key;
  for (int a = 0; a < 3; ++a) {
    if (cell_m > 0.0) {
      key[a] = static_cast<std::int64_t>(std::floor(static_cast<double>(v[a]) / cell_m));
    } else {
      // A weld: the exact value (+0 and -0 are one position).
      const float f = v[a] == 0.0f ? 0.0f : v[a];
      std::int32_t bits;
      std::memcpy(&bits, &f, sizeof(bits));
      key[a] = bits;
    }
  }
  return key;
}

}  // namespace

TriangleMesh DecimateMesh(const TriangleMesh& mesh, double cell_m) {
  // Cluster ids in order of first appearance, so that the output order follows the input.
  std::map<CellKey, int> cluster_of_key;
  std::vector<int> cluster_of_vertex(mesh.vertices.size());
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto [it, inserted] =
        cluster_of_key.emplace(KeyOf(mesh.vertices[i], cell_m), static_cast<int>(sum.size()));
    if (inserted) {
      sum.push_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    cluster_of_vertex[i] = it->second;
    sum[it->second] += mesh.vertices[i].cast<double>();
    ++count[it->second];
  }

  TriangleMesh out;
  std::vector<int> out_index(sum.size(), -1);
  std::set<std::array<int, 3>> seen;
  const int n = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) continue;  // malformed index
    const int a = cluster_of_vertex[t[0]], b = cluster_of_vertex[t[1]],
              c = cluster_of_vertex[t[2]];
    if (a == b || b == c || a == c) continue;  // collapsed to a line or a point
    std::array<int, 3> sorted = {a, b, c};
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) continue;  // the same triangle, maybe wound the other way
    Eigen::Vector3i mapped;
    for (int k = 0; k < 3; ++k) {
      const int cluster = k == 0 ? a : (k == 1 ? b : c);
      if (out_index[cluster] < 0) {
        out_index[cluster] = static_cast<int>(out.vertices.size());
        out.vertices.push_back((sum[cluster] / count[cluster]).cast<float>());
      }
      mapped[k] = out_index[cluster];
    }
    out.triangles.push_back(mapped);
  }
  return out;
}

}  // namespace asu::sim
