#include "asu_fusion/mesh_io.h"

#include "asu_fusion/binary_io.h"

namespace asu::fusion {

Status SaveMeshPly(const TriangleMesh& mesh, const std::string& path) {
  BinaryFileWriter out(path);
  if (!out.openStatus().ok()) return out.openStatus();
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by asu_fusion (map frame, metres)\n"
      "element vertex " +
      std::to_string(mesh.vertices_m.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face " +
      std::to_string(mesh.triangles.size()) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  out.bytes(header.data(), header.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const float xyz[3] = {mesh.vertices_m[i].x(), mesh.vertices_m[i].y(), mesh.vertices_m[i].z()};
    out.bytes(xyz, sizeof(xyz));
    out.bytes(mesh.colors_rgb[i].data(), 3);
  }
  for (const auto& t : mesh.triangles) {
    const std::uint8_t count = 3;
    const std::int32_t indices[3] = {static_cast<std::int32_t>(t[0]),
                                     static_cast<std::int32_t>(t[1]),
                                     static_cast<std::int32_t>(t[2])};
    out.value(count);
    out.bytes(indices, sizeof(indices));
  }
  if (Status s = out.commit(); !s.ok()) return Status::Error("saving mesh: " + s.message());
  return Status::Ok();
}

}  // namespace asu::fusion
