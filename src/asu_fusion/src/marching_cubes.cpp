#include "asu_fusion/marching_cubes.h"

#include <algorithm>
#include <cassert>

namespace asu::fusion {

// Edge e = axis * 4 + j, where j enumerates the two other axes' offsets (the lower one first).
const int kEdgeCorners[kNumCubeEdges][2] = {
    {0, 1}, {2, 3}, {4, 5}, {6, 7},  // along x: (y, z) = (0,0), (1,0), (0,1), (1,1)
    {0, 2}, {1, 3}, {4, 6}, {5, 7},  // along y: (x, z) = (0,0), (1,0), (0,1), (1,1)
    {0, 4}, {1, 5}, {2, 6}, {3, 7},  // along z: (x, y) = (0,0), (1,0), (0,1), (1,1)
};

namespace {

int EdgeBetween(int a, int b) {
  for (int e = 0; e < kNumCubeEdges; ++e) {
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
        (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a)) {
      return e;
    }
  }
  assert(false);
  return -1;
}

struct Face {
  int corners[4];  // counter-clockwise seen from outside the cube
  int edges[4];    // edges[k] joins corners[k] and corners[k + 1]
};

// The six faces (axis a, side s). With (u, w) the next axes in cyclic order, the order
// (0,0), (1,0), (1,1), (0,1) in (u, w) is counter-clockwise seen from +a; reversed for side 0.
std::array<Face, 6> MakeFaces() {
  std::array<Face, 6> faces;
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, w = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const int uw[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      Face& f = faces[2 * a + side];
      for (int k = 0; k < 4; ++k) {
        const int kk = side == 1 ? k : (4 - k) % 4;
        f.corners[k] = (side << a) | (uw[kk][0] << u) | (uw[kk][1] << w);
      }
      for (int k = 0; k < 4; ++k) f.edges[k] = EdgeBetween(f.corners[k], f.corners[(k + 1) % 4]);
    }
  }
  return faces;
}

bool EdgesShareFace(const std::array<Face, 6>& faces, int e1, int e2) {
  for (const Face& f : faces) {
    const bool has1 = std::find(f.edges, f.edges + 4, e1) != f.edges + 4;
    const bool has2 = std::find(f.edges, f.edges + 4, e2) != f.edges + 4;
    if (has1 && has2) return true;
  }
  return false;
}

CubeCase MakeCase(int mask, const std::array<Face, 6>& faces) {
  auto negative = [mask](int corner) { return ((mask >> corner) & 1) != 0; };
  // next[e]: the edge where the segment starting at edge e's crossing ends.
  int next[kNumCubeEdges];
  std::fill(next, next + kNumCubeEdges, -1);
  for (const Face& f : faces) {
    int crossings = 0;
    for (int k = 0; k < 4; ++k)
      crossings += negative(f.corners[k]) != negative(f.corners[(k + 1) % 4]);
    for (int k = 0; k < 4; ++k) {
      if (!negative(f.corners[k])) continue;
      const int enter = f.edges[(k + 3) % 4];  // from the previous (positive) corner into k
      if (crossings == 4) {
        // Separated negative corners: each is cut off on its own.
        next[enter] = f.edges[k];
      } else if (!negative(f.corners[(k + 3) % 4])) {
        // The start of the run of negative corners: the segment ends where the run ends.
        int last = k;
        while (negative(f.corners[(last + 1) % 4])) last = (last + 1) % 4;
        next[enter] = f.edges[last];
      }
    }
  }
  CubeCase result;
  bool visited[kNumCubeEdges] = {};
  for (int start = 0; start < kNumCubeEdges; ++start) {
    if (next[start] < 0 || visited[start]) continue;
    std::vector<std::uint8_t> loop;
    for (int e = start; !visited[e]; e = next[e]) {
      assert(next[e] >= 0);
      visited[e] = true;
      loop.push_back(static_cast<std::uint8_t>(e));
    }
    const int n = static_cast<int>(loop.size());
    bool needs_centre = false;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;  // adjacent around the loop
        needs_centre = needs_centre || EdgesShareFace(faces, loop[i], loop[j]);
      }
    }
    if (needs_centre) {
      const auto centre =
          static_cast<std::uint8_t>(kFirstCentreVertex + result.centred_polygons.size());
      for (int i = 0; i < n; ++i) result.triangles.push_back({centre, loop[i], loop[(i + 1) % n]});
      result.centred_polygons.push_back(loop);
    } else {
      for (int i = 1; i + 1 < n; ++i) result.triangles.push_back({loop[0], loop[i], loop[i + 1]});
    }
  }
  return result;
}

}  // namespace

const std::array<CubeCase, 256>& MarchingCubesTable() {
  static const std::array<CubeCase, 256> table = [] {
    const std::array<Face, 6> faces = MakeFaces();
    std::array<CubeCase, 256> t;
    for (int mask = 0; mask < 256; ++mask) t[mask] = MakeCase(mask, faces);
    return t;
  }();
  return table;
}

}  // namespace asu::fusion
