// Marching-cubes case table, generated at first use rather than copied: for each of the 256 sign
// patterns of a cube's corners, the iso-surface is traced face by face and the resulting closed
// loops are triangulated.
//
// On each face the crossing edges are joined by segments, oriented so that the negative corners
// (behind the surface) lie on their right when the face is seen from outside the cube. A face with
// four crossings (diagonally opposite negative corners) is resolved by one fixed rule: the two
// negative corners are separated. Since that choice depends only on the face's own corners, the
// two cubes sharing a face always draw the same segments, so the surface is closed across cubes.
// Every crossing edge starts exactly one segment and ends another, so the segments form loops.
// A loop is fanned from its first vertex, except when two of its non-adjacent vertices lie on a
// common face (possible only at a four-crossing face): then a fan diagonal could coincide with
// one of the neighbouring cube's, so the loop is fanned around an extra centre vertex instead.
// Triangles are counter-clockwise seen from the positive (free-space) side.
//
// Geometry: corner c sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1); edge e runs along axis
// e / 4 from corner kEdgeCorners[e][0] (its lower end) to kEdgeCorners[e][1].
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace asu::fusion {

constexpr int kNumCubeEdges = 12;
// Triangle vertex ids >= kFirstCentreVertex name the centre of polygon id - kFirstCentreVertex.
constexpr std::uint8_t kFirstCentreVertex = 12;

struct CubeCase {
  std::vector<std::array<std::uint8_t, 3>> triangles;       // vertex ids: edge 0..11 or a centre
  std::vector<std::vector<std::uint8_t>> centred_polygons;  // the edges of each centred polygon
};

// The case of corner signs: bit c set when corner c is negative (value < 0).
const std::array<CubeCase, 256>& MarchingCubesTable();

extern const int kEdgeCorners[kNumCubeEdges][2];
inline int EdgeAxis(int edge) { return edge / 4; }
inline int CornerOffset(int corner, int axis) { return (corner >> axis) & 1; }

}  // namespace asu::fusion
