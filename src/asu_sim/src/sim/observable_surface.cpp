#include "asu_sim/observable_surface.h"

#include <cmath>
#include <unordered_map>

#include "asu_sim/navigability.h"
#include "asu_sim/simulator.h"

namespace asu::sim {

Status ObservableConfig::validate() const {
  if (!(position_step_m >= 0.05 && position_step_m <= 5.0)) {
    return Status::Error("ObservableConfig.position_step_m must be in [0.05, 5] m");
  }
  if (pan_steps < 1 || pan_steps > 360) return Status::Error("ObservableConfig.pan_steps must be in [1, 360]");
  if (image_downscale < 1 || image_downscale > 16) {
    return Status::Error("ObservableConfig.image_downscale must be in [1, 16]");
  }
  if (!(robot_margin_m >= 0.0)) return Status::Error("ObservableConfig.robot_margin_m must be >= 0");
  return Status::Ok();
}

GroundTruthGrid ObservableGroundTruth(const Scene& scene, const GroundTruthGrid& gt,
                                      const RobotConfig& robot, const RenderConfig& render,
                                      const ObservableConfig& config, ObservableStats* stats) {
  const double s = gt.voxel_size_m;
  std::unordered_map<VoxelIndex, std::size_t, IndexHash> index_of;
  index_of.reserve(gt.voxels.size());
  for (std::size_t i = 0; i < gt.voxels.size(); ++i) index_of.emplace(gt.voxels[i].index, i);
  std::vector<std::uint8_t> seen(gt.voxels.size(), 0);

  RenderConfig small = render;
  small.noise.model = DepthNoiseModel::kNone;
  const int k = config.image_downscale;
  small.camera.width_px = render.camera.width_px / k;
  small.camera.height_px = render.camera.height_px / k;
  small.camera.fx_px = render.camera.fx_px / k;
  small.camera.fy_px = render.camera.fy_px / k;
  small.camera.cx_px = (render.camera.cx_px + 0.5) / k - 0.5;
  small.camera.cy_px = (render.camera.cy_px + 0.5) / k - 0.5;
  Renderer renderer(scene, small);
  RenderedFrame frame;

  const FreeSpaceGrid grid =
      BuildFreeSpaceGrid(scene, robot.body_radius_m + config.robot_margin_m, robot.camera_height_m);
  const FreeComponents components = LabelFreeComponents(grid);
  int sx = 0, sy = 0;
  const bool start_ok =
      grid.cellOf(Eigen::Vector2d(scene.start_pose.x_m, scene.start_pose.y_m), &sx, &sy) &&
      components.label[sy * grid.width + sx] >= 0;
  const int component = start_ok ? components.label[sy * grid.width + sx] : -1;
  const int stride = std::max(1, static_cast<int>(std::lround(config.position_step_m / grid.cell_size_m)));
  std::size_t poses = 0;
  for (int y = 0; y < grid.height; y += stride) {
    for (int x = 0; x < grid.width; x += stride) {
      const int label = components.label[y * grid.width + x];
      if (label < 0 || (component >= 0 && label != component)) continue;
      const Eigen::Vector2d c = grid.cellCentre(x, y);
      for (int p = 0; p < config.pan_steps; ++p) {
        const double yaw = 2.0 * M_PI * p / config.pan_steps;
        const Isometry3d T = IsometryFromPose2d(Pose2d{c.x(), c.y(), yaw}) *
                             T_base_pan(robot, 0.0) * T_pan_optical();
        renderer.render(T, &frame);
        ++poses;
        for (int v = 0; v < frame.height_px; ++v) {
          for (int u = 0; u < frame.width_px; ++u) {
            const float d = frame.depth_m[v * frame.width_px + u];
            if (!std::isfinite(d)) continue;
            const VoxelIndex vi = VoxelIndexOf(T * small.camera.backProject(u, v, d), s);
            auto it = index_of.find(vi);
            if (it == index_of.end()) {
              // The nearest 26-neighbour holding ground truth (faces, edges, corners).
              for (int ring = 1; ring <= 3 && it == index_of.end(); ++ring) {
                for (int dz = -1; dz <= 1 && it == index_of.end(); ++dz)
                  for (int dy = -1; dy <= 1 && it == index_of.end(); ++dy)
                    for (int dx = -1; dx <= 1 && it == index_of.end(); ++dx) {
                      if (std::abs(dx) + std::abs(dy) + std::abs(dz) != ring) continue;
                      it = index_of.find(vi + VoxelIndex(dx, dy, dz));
                    }
              }
            }
            if (it != index_of.end()) seen[it->second] = 1;
          }
        }
      }
    }
  }
  GroundTruthGrid out;
  out.voxel_size_m = s;
  for (std::size_t i = 0; i < gt.voxels.size(); ++i) {
    if (seen[i]) out.voxels.push_back(gt.voxels[i]);
  }
  if (stats) {
    stats->poses = poses;
    stats->observable = out.voxels.size();
    stats->unobservable = gt.voxels.size() - out.voxels.size();
  }
  return out;
}

}  // namespace asu::sim
