// asu_volume_tool: inspect a saved TSDF volume and extract its mesh, without ROS.
//   asu_volume_tool info FILE
//   asu_volume_tool mesh FILE --out MESH.ply
#include <cstdio>
#include <string>

#include "asu_core/timing.h"
#include "asu_fusion/mesh_extractor.h"
#include "asu_fusion/mesh_io.h"
#include "asu_fusion/volume_io.h"

namespace {

constexpr char kUsage[] =
    "usage: asu_volume_tool info FILE\n"
    "       asu_volume_tool mesh FILE --out MESH.ply\n"
    "info prints a TSDF volume file's header; mesh writes its surface as a PLY mesh.\n";

int Usage() {
  std::fputs(kUsage, stderr);
  return 2;
}

int Fail(const asu::Status& s) {
  std::fprintf(stderr, "asu_volume_tool: %s\n", s.message().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace asu::fusion;
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (argc < 3) return Usage();
  const std::string command = argv[1], path = argv[2];
  std::string out;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      return Usage();
    }
  }
  if ((command != "info" && command != "mesh") || (command == "mesh" && out.empty()))
    return Usage();

  VolumeFileInfo info;
  if (asu::Status s = ReadVolumeHeader(path, &info); !s.ok()) return Fail(s);
  TsdfConfig config;
  config.voxel_size_m = info.voxel_size_m;
  config.block_size_voxels = info.block_size_voxels;
  config.truncation_distance_m = info.truncation_distance_m;
  config.max_weight = info.max_weight;
  config.max_blocks = static_cast<std::size_t>(info.num_blocks) + 1;
  if (asu::Status s = config.validate(); !s.ok()) return Fail(s);
  TsdfVolume volume(config);
  asu::Stopwatch load_watch;
  if (asu::Status s = LoadVolume(path, &volume); !s.ok()) return Fail(s);
  const double load_ms = load_watch.elapsedMs();

  std::size_t observed = 0;
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(1 << 30), hi = -lo;
  for (const auto& entry : volume.blocks()) {
    for (float w : entry.second->weight) observed += w > 0.0f ? 1 : 0;
    lo = lo.cwiseMin(entry.first);
    hi = hi.cwiseMax(entry.first);
  }
  std::printf("file: %s (format version %u, loaded in %.1f ms)\n", path.c_str(), info.version,
              load_ms);
  std::printf(
      "voxel_size_m: %g  block_size_voxels: %d  truncation_distance_m: %g  max_weight: %g\n",
      info.voxel_size_m, info.block_size_voxels, info.truncation_distance_m, info.max_weight);
  std::printf("blocks: %zu  observed voxels: %zu\n", volume.numBlocks(), observed);
  if (volume.numBlocks() > 0) {
    const double b = config.blockSizeM();
    std::printf("extent (map, m): [%.2f, %.2f] x [%.2f, %.2f] x [%.2f, %.2f]\n", lo.x() * b,
                (hi.x() + 1) * b, lo.y() * b, (hi.y() + 1) * b, lo.z() * b, (hi.z() + 1) * b);
  }
  if (command == "mesh") {
    MeshExtractor extractor;
    asu::Stopwatch mesh_watch;
    extractor.rebuildAll(volume);
    const TriangleMesh mesh = extractor.wholeMesh();
    const double mesh_ms = mesh_watch.elapsedMs();
    if (asu::Status s = SaveMeshPly(mesh, out); !s.ok()) return Fail(s);
    std::printf("mesh: %zu vertices, %zu triangles in %.1f ms -> %s\n", mesh.vertices_m.size(),
                mesh.triangles.size(), mesh_ms, out.c_str());
  }
  return 0;
}
