// Surface points of the mesh as a PCL cloud (the mesh vertices with their colours), what the node
// publishes as sensor_msgs/PointCloud2 through pcl_conversions.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "asu_fusion/mesh.h"

namespace asu::fusion {

pcl::PointCloud<pcl::PointXYZRGB> SurfacePointCloud(const TriangleMesh& mesh);

}  // namespace asu::fusion
