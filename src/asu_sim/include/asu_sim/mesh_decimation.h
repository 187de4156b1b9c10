// Vertex-clustering decimation of triangle meshes: the space is cut into cubic cells of a given
// size (aligned to the origin), all vertices in one cell merge into one (their mean), and the
// triangles that lose a corner to the merge (two or three corners in one cell) or repeat another
// triangle are dropped. Deterministic (no hashing order, no randomness): the output depends only
// on the input and the cell size. Shapes smaller than a cell vanish, so choose the cell well
// below the smallest part worth keeping (2 to 3 cm for furniture).
#pragma once

#include <cstddef>

#include "asu_sim/scene.h"

namespace asu::sim {

// cell_m <= 0 merges only vertices at exactly the same position (a weld).
TriangleMesh DecimateMesh(const TriangleMesh& mesh, double cell_m);

}  // namespace asu::sim
