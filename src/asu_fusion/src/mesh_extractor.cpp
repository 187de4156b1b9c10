#include "asu_fusion/mesh_extractor.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "asu_fusion/marching_cubes.h"

namespace asu::fusion {
namespace {

// The block's voxels plus the first layer of its +x/+y/+z neighbours: (s+1)^3 samples.
struct LocalGrid {
  int n = 0;
  std::vector<float> tsdf_m, weight;
  std::vector<std::uint8_t> rgb;
};

// Returns false when no cube can hold surface: no observed voxel below zero, or none at or above
// (then the block's mesh is empty and the cubes need not be visited).
bool FillLocalGrid(const TsdfVolume& volume, const TsdfBlock& self, float min_weight,
                   LocalGrid* g) {
  const int s = volume.config().block_size_voxels;
  const int n = s + 1;
  g->n = n;
  g->tsdf_m.assign(n * n * n, 0.0f);
  g->weight.assign(n * n * n, 0.0f);
  g->rgb.assign(3 * n * n * n, 0);
  bool any_negative = false, any_positive = false;
  for (int d = 0; d < 8; ++d) {
    const int dx = d & 1, dy = (d >> 1) & 1, dz = (d >> 2) & 1;
    const TsdfBlock* b = d == 0 ? &self : volume.findBlock(self.index + BlockIndex(dx, dy, dz));
    if (!b) continue;
    // From a neighbour only its first slice along each offset axis is needed.
    for (int z = 0; z < (dz ? 1 : s); ++z) {
      for (int y = 0; y < (dy ? 1 : s); ++y) {
        for (int x = 0; x < (dx ? 1 : s); ++x) {
          const int src = x + s * (y + s * z);
          const int dst = (x + dx * s) + n * ((y + dy * s) + n * (z + dz * s));
          g->tsdf_m[dst] = b->tsdf_m[src];
          g->weight[dst] = b->weight[src];
          for (int c = 0; c < 3; ++c) g->rgb[3 * dst + c] = b->rgb[3 * src + c];
          if (b->weight[src] > min_weight) {
            any_negative = any_negative || b->tsdf_m[src] < 0.0f;
            any_positive = any_positive || b->tsdf_m[src] >= 0.0f;
          }
        }
      }
    }
  }
  return any_negative && any_positive;
}

struct EdgeKey {
  int x, y, z, axis;
  bool operator==(const EdgeKey& o) const {
    return x == o.x && y == o.y && z == o.z && axis == o.axis;
  }
};
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    return IndexHash()(Eigen::Vector3i(k.x, k.y, k.z)) * 3u + static_cast<std::size_t>(k.axis);
  }
};

}  // namespace

void MeshBlock(const TsdfVolume& volume, const BlockIndex& index, const MeshConfig& config,
               BlockMesh* out) {
  *out = BlockMesh();
  const TsdfBlock* self = volume.findBlock(index);
  if (!self) return;
  const int s = volume.config().block_size_voxels;
  const double voxel_m = volume.config().voxel_size_m;
  thread_local LocalGrid g;  // scratch, reused across blocks
  if (!FillLocalGrid(volume, *self, config.min_weight, &g)) return;
  const int n = g.n;
  const int stride[3] = {1, n, n * n};
  const std::array<CubeCase, 256>& table = MarchingCubesTable();
  thread_local std::vector<std::int32_t> vertex_of_edge;
  vertex_of_edge.assign(3 * n * n * n, -1);
  TriangleMesh& mesh = out->mesh;

  auto edge_vertex = [&](int cube, int edge) -> std::uint32_t {
    const int axis = EdgeAxis(edge);
    const int c0 = kEdgeCorners[edge][0];
    const int l0 = cube + CornerOffset(c0, 0) * stride[0] + CornerOffset(c0, 1) * stride[1] +
                   CornerOffset(c0, 2) * stride[2];
    const std::uint32_t id = static_cast<std::uint32_t>(3 * l0 + axis);
    if (vertex_of_edge[id] >= 0) return static_cast<std::uint32_t>(vertex_of_edge[id]);
    const int l1 = l0 + stride[axis];
    const float v0 = g.tsdf_m[l0], v1 = g.tsdf_m[l1];
    const float t = v0 / (v0 - v1);  // the corners differ in sign, so v0 != v1
    const int lx = l0 % n, ly = (l0 / n) % n, lz = l0 / (n * n);
    Eigen::Vector3d p =
        (index * s + VoxelIndex(lx, ly, lz)).cast<double>() + Eigen::Vector3d::Constant(0.5);
    p[axis] += t;
    mesh.vertices_m.push_back((p * voxel_m).cast<float>());
    std::array<std::uint8_t, 3> rgb;
    for (int c = 0; c < 3; ++c) {
      const float mixed =
          g.rgb[3 * l0 + c] + t * (static_cast<float>(g.rgb[3 * l1 + c]) - g.rgb[3 * l0 + c]);
      rgb[c] = static_cast<std::uint8_t>(std::clamp(mixed + 0.5f, 0.0f, 255.0f));
    }
    mesh.colors_rgb.push_back(rgb);
    out->edge_ids.push_back(id);
    vertex_of_edge[id] = static_cast<std::int32_t>(mesh.vertices_m.size() - 1);
    return static_cast<std::uint32_t>(mesh.vertices_m.size() - 1);
  };

  // A corner at the truncation (within rounding) only says "at least this far": a sign change
  // to such a corner does not place a surface.
  const float clamped_m =
      static_cast<float>(volume.config().truncation_distance_m) * (1.0f - 1e-4f);
  for (int z = 0; z < s; ++z) {
    for (int y = 0; y < s; ++y) {
      for (int x = 0; x < s; ++x) {
        const int cube = x + n * (y + n * z);
        int mask = 0;
        bool observed = true;
        for (int c = 0; c < 8 && observed; ++c) {
          const int l =
              cube + (c & 1) * stride[0] + ((c >> 1) & 1) * stride[1] + ((c >> 2) & 1) * stride[2];
          observed = g.weight[l] > config.min_weight &&
                     !(config.skip_truncated_corners && std::abs(g.tsdf_m[l]) >= clamped_m);
          mask |= (g.tsdf_m[l] < 0.0f ? 1 : 0) << c;
        }
        if (!observed || mask == 0 || mask == 255) continue;
        const CubeCase& cc = table[mask];
        std::uint32_t centres[4];
        for (std::size_t p = 0; p < cc.centred_polygons.size(); ++p) {
          Eigen::Vector3f sum = Eigen::Vector3f::Zero();
          Eigen::Vector3f rgb_sum = Eigen::Vector3f::Zero();
          for (std::uint8_t e : cc.centred_polygons[p]) {
            const std::uint32_t v = edge_vertex(cube, e);
            sum += mesh.vertices_m[v];
            for (int c = 0; c < 3; ++c) rgb_sum[c] += mesh.colors_rgb[v][c];
          }
          const float inv = 1.0f / static_cast<float>(cc.centred_polygons[p].size());
          mesh.vertices_m.push_back(sum * inv);
          mesh.colors_rgb.push_back({static_cast<std::uint8_t>(rgb_sum[0] * inv + 0.5f),
                                     static_cast<std::uint8_t>(rgb_sum[1] * inv + 0.5f),
                                     static_cast<std::uint8_t>(rgb_sum[2] * inv + 0.5f)});
          out->edge_ids.push_back(BlockMesh::kCentreVertex);
          centres[p] = static_cast<std::uint32_t>(mesh.vertices_m.size() - 1);
        }
        for (const auto& tri : cc.triangles) {
          std::array<std::uint32_t, 3> t;
          for (int k = 0; k < 3; ++k) {
            t[k] = tri[k] >= kFirstCentreVertex ? centres[tri[k] - kFirstCentreVertex]
                                                : edge_vertex(cube, tri[k]);
          }
          mesh.triangles.push_back(t);
        }
      }
    }
  }
}

std::vector<BlockIndex> MeshExtractor::update(const TsdfVolume& volume,
                                              const std::vector<BlockIndex>& changed) {
  block_size_voxels_ = volume.config().block_size_voxels;
  std::set<BlockIndex, BlockIndexLess> todo;
  for (const BlockIndex& b : changed) {
    for (int d = 0; d < 8; ++d) todo.insert(b - BlockIndex(d & 1, (d >> 1) & 1, (d >> 2) & 1));
  }
  std::vector<BlockIndex> remeshed;
  BlockMesh mesh;
  for (const BlockIndex& b : todo) {
    MeshBlock(volume, b, config_, &mesh);
    if (mesh.mesh.triangles.empty()) {
      if (meshes_.erase(b) > 0) remeshed.push_back(b);
      continue;
    }
    meshes_[b] = std::move(mesh);
    remeshed.push_back(b);
  }
  return remeshed;
}

void MeshExtractor::rebuildAll(const TsdfVolume& volume) {
  meshes_.clear();
  update(volume, volume.blockIndices());
}

const BlockMesh* MeshExtractor::blockMesh(const BlockIndex& index) const {
  auto it = meshes_.find(index);
  return it == meshes_.end() ? nullptr : &it->second;
}

std::size_t MeshExtractor::numTriangles() const {
  std::size_t n = 0;
  for (const auto& entry : meshes_) n += entry.second.mesh.triangles.size();
  return n;
}

TriangleMesh MeshExtractor::wholeMesh() const {
  std::vector<BlockIndex> order;
  order.reserve(meshes_.size());
  for (const auto& entry : meshes_) order.push_back(entry.first);
  std::sort(order.begin(), order.end(), BlockIndexLess());
  const int s = block_size_voxels_;
  const int n = s + 1;
  TriangleMesh whole;
  std::unordered_map<EdgeKey, std::uint32_t, EdgeKeyHash> shared;
  std::vector<std::uint32_t> remap;
  for (const BlockIndex& b : order) {
    const BlockMesh& bm = meshes_.at(b);
    remap.resize(bm.mesh.vertices_m.size());
    for (std::size_t v = 0; v < bm.mesh.vertices_m.size(); ++v) {
      const std::uint32_t id = bm.edge_ids[v];
      bool unique_to_block = id == BlockMesh::kCentreVertex;
      EdgeKey key{0, 0, 0, 0};
      if (!unique_to_block) {
        const int axis = static_cast<int>(id % 3);
        const int l = static_cast<int>(id / 3);
        const int c[3] = {l % n, (l / n) % n, l / (n * n)};
        // Only this block's cubes use the edge when, across the edge, every cube around it lies
        // inside the block: coordinates 1..s-1 on the other axes, below s along the edge.
        unique_to_block = c[axis] < s;
        for (int k = 0; k < 3; ++k) {
          if (k != axis) unique_to_block = unique_to_block && c[k] >= 1 && c[k] <= s - 1;
        }
        key = EdgeKey{b.x() * s + c[0], b.y() * s + c[1], b.z() * s + c[2], axis};
      }
      if (!unique_to_block) {
        auto it = shared.find(key);
        if (it != shared.end()) {
          remap[v] = it->second;
          continue;
        }
        shared.emplace(key, static_cast<std::uint32_t>(whole.vertices_m.size()));
      }
      remap[v] = static_cast<std::uint32_t>(whole.vertices_m.size());
      whole.vertices_m.push_back(bm.mesh.vertices_m[v]);
      whole.colors_rgb.push_back(bm.mesh.colors_rgb[v]);
    }
    for (const auto& t : bm.mesh.triangles)
      whole.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  }
  return whole;
}

}  // namespace asu::fusion
