#include "asu_eval/reference_insertion.h"

#include <vector>

namespace asu::occupancy {

octomap::Pointcloud PointCloudOf(const DepthFrame& frame, const Isometry3d& T_map_optical,
                                 const OccupancyConfig& config) {
  std::vector<PixelRay> rays;
  PixelCounts counts;
  PixelRaysOf(frame, T_map_optical, config.max_range_m, 0.0, &rays, &counts);
  octomap::Pointcloud cloud;
  cloud.reserve(rays.size());
  for (const PixelRay& r : rays) cloud.push_back(r.point_map);
  return cloud;
}

Status InsertFrameWithOctomap(const DepthFrame& frame, const Isometry3d& T_map_optical,
                              const OccupancyConfig& config, octomap::OcTree* tree) {
  if (Status s = frame.validate(); !s.ok()) return s;
  if (!T_map_optical.matrix().allFinite()) return Status::Error("camera pose is not finite");
  const octomap::point3d origin = SensorOriginOf(T_map_optical);
  if (config.nan_clear_range_m <= 0.0) {
    tree->insertPointCloud(PointCloudOf(frame, T_map_optical, config), origin, config.max_range_m);
    return Status::Ok();
  }
  std::vector<PixelRay> rays;
  PixelCounts counts;
  PixelRaysOf(frame, T_map_optical, config.max_range_m, config.nan_clear_range_m, &rays, &counts);
  octomap::Pointcloud cloud;
  for (const PixelRay& r : rays) {
    if (r.kind != RayKind::kClear) cloud.push_back(r.point_map);
  }
  octomap::KeySet free_cells, occupied_cells;
  tree->computeUpdate(cloud, origin, free_cells, occupied_cells, config.max_range_m);
  octomap::KeyRay ray;
  for (const PixelRay& r : rays) {
    if (r.kind != RayKind::kClear || !tree->computeRayKeys(origin, r.point_map, ray)) continue;
    for (const octomap::OcTreeKey& k : ray) {
      if (!occupied_cells.count(k)) free_cells.insert(k);
    }
  }
  for (const octomap::OcTreeKey& k : free_cells) tree->updateNode(k, false, false);
  for (const octomap::OcTreeKey& k : occupied_cells) tree->updateNode(k, true, false);
  return Status::Ok();
}

}  // namespace asu::occupancy
