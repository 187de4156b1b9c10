#include "asu_fusion/surface_points.h"

namespace asu::fusion {

pcl::PointCloud<pcl::PointXYZRGB> SurfacePointCloud(const TriangleMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  cloud.reserve(mesh.vertices_m.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    pcl::PointXYZRGB p;
    p.x = mesh.vertices_m[i].x();
    p.y = mesh.vertices_m[i].y();
    p.z = mesh.vertices_m[i].z();
    p.r = mesh.colors_rgb[i][0];
    p.g = mesh.colors_rgb[i][1];
    p.b = mesh.colors_rgb[i][2];
    cloud.push_back(p);
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

}  // namespace asu::fusion
