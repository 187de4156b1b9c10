// Writes a TriangleMesh as a binary little-endian PLY (vertex: float x y z, uchar red green blue;
// face: list uchar int vertex_indices), the layout MeshLab, CloudCompare, Open3D and PCL read.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_fusion/mesh.h"

namespace asu::fusion {

// Written through a temporary file and a rename; the error names the file.
Status SaveMeshPly(const TriangleMesh& mesh, const std::string& path);

}  // namespace asu::fusion
