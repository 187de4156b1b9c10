#include "asu_sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace asu::sim {
namespace {

bool IsStructure(ClassId c) {
  return c == ToId(SemanticClass::kWall) || c == ToId(SemanticClass::kFloor) ||
         c == ToId(SemanticClass::kCeiling);
}

struct Candidate {
  ClassId class_id;
  InstanceId instance_id;
  float area_m2;  // area of the triangle that put it there
};

bool Wins(const Candidate& a, const Candidate& b) {
  const bool sa = IsStructure(a.class_id), sb = IsStructure(b.class_id);
  if (sa != sb) return !sa;  // furniture over structure
  if (a.area_m2 != b.area_m2) return a.area_m2 > b.area_m2;
  return a.instance_id < b.instance_id;  // deterministic tie break
}

}  // namespace

GroundTruthGrid ComputeGroundTruth(const Scene& scene, double voxel_size_m) {
  // Samples every triangle on a barycentric lattice finer than a third of a voxel. Points below
  // the floor top or above the ceiling can never be observed and are left out.
  const std::vector<WorldTriangle> tris = SceneTriangles(scene, 24);
  const double spacing_m = voxel_size_m / 3.0;
  const double z_min_m = -1e-3, z_max_m = scene.wall_height_m + 1e-3;
  std::unordered_map<VoxelIndex, Candidate, IndexHash> cells;
  for (const WorldTriangle& t : tris) {
    const Eigen::Vector3d a = t.v[0].cast<double>(), b = t.v[1].cast<double>(), c = t.v[2].cast<double>();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > 0.0)) continue;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing_m)));
    const Candidate cand{t.class_id, t.instance_id, static_cast<float>(area)};
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n - i; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
        if (p.z() < z_min_m || p.z() > z_max_m) continue;
        auto [it, inserted] = cells.try_emplace(VoxelIndexOf(p, voxel_size_m), cand);
        if (!inserted && Wins(cand, it->second)) it->second = cand;
      }
    }
  }
  GroundTruthGrid grid;
  grid.voxel_size_m = voxel_size_m;
  grid.voxels.reserve(cells.size());
  for (const auto& [index, cand] : cells) grid.voxels.push_back({index, cand.class_id, cand.instance_id});
  std::sort(grid.voxels.begin(), grid.voxels.end(), [](const LabeledVoxel& l, const LabeledVoxel& r) {
    if (l.index.z() != r.index.z()) return l.index.z() < r.index.z();
    if (l.index.y() != r.index.y()) return l.index.y() < r.index.y();
    return l.index.x() < r.index.x();
  });
  return grid;
}

Status SaveGroundTruthPly(const GroundTruthGrid& grid, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Status::Error(path + ": cannot open for writing");
  char size_text[64];
  std::snprintf(size_text, sizeof(size_text), "%.9g", grid.voxel_size_m);
  out << "ply\nformat binary_little_endian 1.0\n"
      << "comment ASU ground truth: surface voxels, index i covers [i*s, (i+1)*s) in the map frame\n"
      << "comment voxel_size_m " << size_text << "\n"
      << "element voxel " << grid.voxels.size() << "\n"
      << "property int x\nproperty int y\nproperty int z\n"
      << "property ushort class_id\nproperty ushort instance_id\nend_header\n";
  for (const LabeledVoxel& v : grid.voxels) {
    char rec[16];
    const std::int32_t xyz[3] = {v.index.x(), v.index.y(), v.index.z()};
    std::memcpy(rec, xyz, 12);
    std::memcpy(rec + 12, &v.class_id, 2);
    std::memcpy(rec + 14, &v.instance_id, 2);
    out.write(rec, sizeof(rec));
  }
  if (!out) return Status::Error(path + ": write failed");
  return Status::Ok();
}

Status LoadGroundTruthPly(const std::string& path, GroundTruthGrid* grid) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open ground-truth file");
  std::string line;
  std::getline(in, line);
  if (line != "ply") return Status::Error(path + ": line 1: not a PLY file");
  GroundTruthGrid g;
  g.voxel_size_m = 0.0;
  long long count = -1;
  int line_no = 1;
  std::vector<std::string> props;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "end_header") break;
    if (word == "format" && line != "format binary_little_endian 1.0") {
      return Status::Error(path + ": line " + std::to_string(line_no) + ": expected binary_little_endian");
    } else if (word == "comment") {
      std::string key;
      if (s >> key && key == "voxel_size_m") s >> g.voxel_size_m;
    } else if (word == "element") {
      std::string name;
      s >> name >> count;
      if (name != "voxel" || count < 0) {
        return Status::Error(path + ": line " + std::to_string(line_no) + ": expected 'element voxel N'");
      }
    } else if (word == "property") {
      std::string type, name;
      s >> type >> name;
      props.push_back(type + " " + name);
    }
  }
  const std::vector<std::string> expected = {"int x", "int y", "int z", "ushort class_id", "ushort instance_id"};
  if (props != expected) return Status::Error(path + ": header: properties are not int x y z, ushort class_id instance_id");
  if (count < 0) return Status::Error(path + ": header: no 'element voxel' line");
  if (!(g.voxel_size_m > 0.0)) return Status::Error(path + ": header: missing 'comment voxel_size_m'");
  g.voxels.resize(count);
  for (long long i = 0; i < count; ++i) {
    char rec[16];
    if (!in.read(rec, sizeof(rec))) {
      return Status::Error(path + ": truncated after " + std::to_string(i) + " of " + std::to_string(count) + " voxels");
    }
    std::int32_t xyz[3];
    std::memcpy(xyz, rec, 12);
    LabeledVoxel& v = g.voxels[i];
    v.index = VoxelIndex(xyz[0], xyz[1], xyz[2]);
    std::memcpy(&v.class_id, rec + 12, 2);
    std::memcpy(&v.instance_id, rec + 14, 2);
    if (v.class_id >= kNumClasses) return Status::Error(path + ": voxel " + std::to_string(i) + ": invalid class id");
  }
  *grid = std::move(g);
  return Status::Ok();
}

}  // namespace asu::sim
