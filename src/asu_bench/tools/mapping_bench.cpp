// asu_mapping_bench: TSDF fusion and occupancy on a fixed, seeded 300-frame trajectory through a
// generated house, rendered by the asu_sim core with ground-truth poses (Release, one thread).
//   asu_mapping_bench [--seed N] [--area M2] [--frames N] [--json FILE]
//                     [--dump-frames DIR] [--our-mesh FILE.ply]
// Fusion: median integration ms per frame (asu_fusion::TsdfIntegrator), incremental meshing ms.
// Occupancy: median ms per frame of our inserter and of plain OcTree::insertPointCloud on the same
// full-resolution frame, the speed-up (total time theirs / ours) and the agreement of the two maps.
// --dump-frames writes the frames, poses and the observed ground-truth surface for the Open3D peer
// (src/asu_bench/scripts/open3d_tsdf_peer.py), which also scores both meshes.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numeric>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_set>

#include "asu_sim/survey_trajectory.h"
#include "asu_core/timing.h"
#include "asu_fusion/mesh_extractor.h"
#include "asu_fusion/mesh_io.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_eval/map_comparison.h"
#include "asu_occupancy/occupancy_map.h"
#include "asu_eval/reference_insertion.h"
#include "asu_sim/renderer.h"
#include "asu_sim/scene_source.h"

namespace {

using namespace asu;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
double Sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

bool WriteRaw(const std::string& path, const void* data, std::size_t bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  return static_cast<bool>(out);
}

// Observed ground-truth surface: noise-free depth back-projected (every 4th pixel), one point per
// centimetre cell.
void AddGroundTruthPoints(const sim::RenderedFrame& clean, const PinholeCamera& cam,
                          const Isometry3d& T_map_optical, std::unordered_set<Eigen::Vector3i, IndexHash>* cells,
                          std::vector<float>* points) {
  for (int v = 0; v < clean.height_px; v += 4) {
    for (int u = 0; u < clean.width_px; u += 4) {
      const float d = clean.depth_m[v * clean.width_px + u];
      if (!std::isfinite(d)) continue;
      const Eigen::Vector3d p = T_map_optical * cam.backProject(u, v, d);
      if (cells->insert(VoxelIndexOf(p, 0.01)).second) {
        points->insert(points->end(), {float(p.x()), float(p.y()), float(p.z())});
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t seed = 3;
  double area_m2 = 150.0;
  int frames = 300;
  std::string json_path, dump_dir, mesh_path;
  constexpr char kUsage[] =
      "usage: asu_mapping_bench [--seed N] [--area M2] [--frames N] [--json FILE]"
      " [--dump-frames DIR] [--our-mesh FILE.ply]\n";
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "asu_mapping_bench: " << k << ": missing value\n" << kUsage;
      return 2;
    }
    const std::string v = argv[i + 1];
    if (k == "--seed") seed = static_cast<std::uint32_t>(std::stoul(v));
    else if (k == "--area") area_m2 = std::stod(v);
    else if (k == "--frames") frames = std::stoi(v);
    else if (k == "--json") json_path = v;
    else if (k == "--dump-frames") dump_dir = v;
    else if (k == "--our-mesh") mesh_path = v;
    else {
      std::cerr << kUsage;
      return 2;
    }
  }
  sim::SceneRequest request;
  request.seed = seed;
  request.house.target_floor_area_m2 = area_m2;
  sim::Scene scene;
  std::vector<std::string> report;
  if (Status s = sim::LoadSceneFromRequest(request, &scene, &report); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 1;
  }
  const sim::RobotConfig robot;
  sim::SurveyConfig survey;
  survey.num_frames = frames;
  survey.seed = seed;
  std::vector<sim::SurveyPose> poses;
  if (Status s = sim::MakeSurveyTrajectory(scene, robot, survey, &poses); !s.ok()) {
    std::cerr << "trajectory: " << s.message() << "\n";
    return 1;
  }
  sim::RenderConfig noisy_config;  // Kinect v1, Gaussian sigma 0.03 m (the paper's sensor)
  noisy_config.noise.seed = seed;
  sim::RenderConfig clean_config = noisy_config;
  clean_config.noise.model = sim::DepthNoiseModel::kNone;
  sim::Renderer noisy(scene, noisy_config), clean(scene, clean_config);
  const PinholeCamera& cam = noisy_config.camera;

  fusion::TsdfConfig tsdf_config;
  fusion::TsdfVolume volume(tsdf_config);
  fusion::TsdfIntegrator integrator;
  fusion::MeshExtractor mesher;
  occupancy::OccupancyConfig occ_config;
  occupancy::OccupancyMap occ(occ_config);
  std::unique_ptr<octomap::OcTree> reference = occupancy::MakeOcTree(occ_config);

  std::vector<double> fusion_ms, mesh_ms, occ_ms, octomap_ms;
  std::unordered_set<Eigen::Vector3i, IndexHash> gt_cells;
  std::vector<float> gt_points;
  nlohmann::json dump_meta;
  sim::RenderedFrame frame, clean_frame;
  for (int i = 0; i < frames; ++i) {
    const Isometry3d& T = poses[i].T_map_optical;
    noisy.render(T, &frame);
    clean.render(T, &clean_frame);
    AddGroundTruthPoints(clean_frame, cam, T, &gt_cells, &gt_points);

    const DepthImageView depth{frame.width_px, frame.height_px, frame.depth_m.data()};
    const fusion::ColorImageView color{frame.width_px, frame.height_px, frame.rgb.data()};
    fusion::IntegrationResult result;
    Stopwatch fw;
    if (Status s = integrator.integrate(depth, &color, cam, T, &volume, &result); !s.ok()) {
      std::cerr << "frame " << i << ": " << s.message() << "\n";
      return 1;
    }
    fusion_ms.push_back(fw.elapsedMs());
    Stopwatch mw;
    mesher.update(volume, result.changed_blocks);
    mesh_ms.push_back(mw.elapsedMs());

    const occupancy::DepthFrame occ_frame{cam, depth};
    Stopwatch ow;
    if (Status s = occ.insertFrame(occ_frame, T); !s.ok()) {
      std::cerr << "frame " << i << ": " << s.message() << "\n";
      return 1;
    }
    occ_ms.push_back(ow.elapsedMs());
    Stopwatch rw;
    occupancy::InsertFrameWithOctomap(occ_frame, T, occ_config, reference.get());
    octomap_ms.push_back(rw.elapsedMs());

    if (!dump_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof(name), "/depth_%04d.f32", i);
      bool ok = WriteRaw(dump_dir + name, frame.depth_m.data(), frame.depth_m.size() * sizeof(float));
      std::snprintf(name, sizeof(name), "/rgb_%04d.u8", i);
      ok = ok && WriteRaw(dump_dir + name, frame.rgb.data(), frame.rgb.size());
      if (!ok) {
        std::cerr << dump_dir << ": cannot write frame " << i << "\n";
        return 1;
      }
      std::vector<double> m(16);
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) m[r * 4 + c] = T.matrix()(r, c);
      }
      dump_meta["T_map_optical"].push_back(m);
    }
    if ((i + 1) % 50 == 0) std::fprintf(stderr, "  %d/%d frames\n", i + 1, frames);
  }
  const occupancy::MapAgreement agreement = occupancy::CompareMaps(occ.tree(), *reference);
  const fusion::TriangleMesh mesh = mesher.wholeMesh();
  if (!mesh_path.empty()) {
    if (Status s = fusion::SaveMeshPly(mesh, mesh_path); !s.ok()) {
      std::cerr << s.message() << "\n";
      return 1;
    }
  }
  if (!dump_dir.empty()) {
    dump_meta["width_px"] = cam.width_px;
    dump_meta["height_px"] = cam.height_px;
    dump_meta["intrinsics"] = {{"fx_px", cam.fx_px}, {"fy_px", cam.fy_px}, {"cx_px", cam.cx_px}, {"cy_px", cam.cy_px}};
    dump_meta["voxel_size_m"] = tsdf_config.voxel_size_m;
    dump_meta["truncation_distance_m"] = tsdf_config.truncation_distance_m;
    dump_meta["max_depth_m"] = tsdf_config.max_depth_m;
    std::ofstream(dump_dir + "/frames.json") << dump_meta.dump();
    if (!WriteRaw(dump_dir + "/gt_points.f32", gt_points.data(), gt_points.size() * sizeof(float))) {
      std::cerr << dump_dir << ": cannot write gt_points.f32\n";
      return 1;
    }
  }
  nlohmann::json j;
  j["seed"] = seed;
  j["frames"] = frames;
  j["scene_area_m2"] = scene.floor_area_m2;
  j["voxel_size_m"] = tsdf_config.voxel_size_m;
  j["truncation_distance_m"] = tsdf_config.truncation_distance_m;
  j["fusion_ms_per_frame"] = Median(fusion_ms);
  j["fusion_blocks"] = volume.numBlocks();
  j["fusion_mesh_triangles"] = mesh.triangles.size();
  j["mesh_update_ms_per_frame"] = Median(mesh_ms);
  j["occupancy_ms_per_frame"] = Median(occ_ms);
  j["octomap_ms_per_frame"] = Median(octomap_ms);
  j["occupancy_speedup_vs_octomap"] = Sum(octomap_ms) / Sum(occ_ms);
  j["occupancy_agreement"] = agreement.fraction();
  j["occupancy_compared_voxels"] = agreement.compared;
  j["occupancy_occupied_vs_free"] = agreement.occupied_vs_free;
  std::printf("fusion: %.2f ms/frame median, %zu blocks, mesh %zu triangles (incremental meshing %.2f ms/frame)\n",
              Median(fusion_ms), volume.numBlocks(), mesh.triangles.size(), Median(mesh_ms));
  std::printf("occupancy: ours %.2f ms/frame, OctoMap insertPointCloud %.1f ms/frame: %.1fx; agreement %.4f over %zu voxels\n",
              Median(occ_ms), Median(octomap_ms), Sum(octomap_ms) / Sum(occ_ms), agreement.fraction(),
              agreement.compared);
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << json_path << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
