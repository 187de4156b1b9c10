// Free functions between ROS messages and the occupancy core's types.
#pragma once

#include <asu_msgs/OccupancyInfo.h>
#include <asu_msgs/Octomap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_occupancy/coarse_info_layer.h"
#include "asu_occupancy/depth_frame.h"
#include "asu_occupancy/obstacle_map_2d.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy::ros_conv {

// A depth image with its camera: the pixels decoded into *pixels by asu_ros_common's
// DepthImageFromMsg (32FC1 metres; 16UC1 and mono16 millimetres, 0 = no return), *frame viewing
// them. Errors: those of the decoder and of camera_info, a size differing from camera_info.
Status FromDepthImage(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      DepthImage* pixels, DepthFrame* frame);

// The binary stream of octomap_msgs::binaryMapToMsg; header left to the caller.
void ToOctomapMsg(const octomap::OcTree& tree, asu_msgs::Octomap* msg);
// The inverse (binary maps of type "OcTree" only); a malformed message is an error.
Status FromOctomapMsg(const asu_msgs::Octomap& msg, std::unique_ptr<octomap::OcTree>* tree);

// Grid geometry into info (origin at the corner of cell (0, 0), z = 0); header left to the caller.
void ToOccupancyGridMsg(const ObstacleGrid& grid, nav_msgs::OccupancyGrid* msg);
// The distance field as a 32FC1 image with the obstacle map's geometry: pixel (col, row) is
// grid cell (col, row), row 0 at the grid's smallest y (the layout of OccupancyGrid.data);
// metres, +inf where the map has no obstacle.
void ToDistanceImageMsg(const DistanceField& field, sensor_msgs::Image* msg);
ObstacleGrid FromOccupancyGridMsg(const nav_msgs::OccupancyGrid& msg);

// Voxel centres as an xyz float32 cloud (unordered, height 1).
void ToVoxelCloudMsg(const std::vector<VoxelIndex>& voxels, double voxel_size_m,
                     sensor_msgs::PointCloud2* msg);

// Every cell of the layer, sorted by (x, y, z), with the grid of config and the expected gain of
// an unknown voxel under its sensor model; header left to the caller.
void ToOccupancyInfoMsg(const CoarseInfoLayer& layer, const OccupancyConfig& config,
                        asu_msgs::OccupancyInfo* msg);
// The inverse. Malformed (an error, out untouched): cells not x, y, z triples, per-cell arrays of
// another length, cell_voxels 0, a voxel size that is not positive and finite, a non-finite or
// negative gain, counts beyond the cell's volume or occupied + frontier > known.
Status FromOccupancyInfoMsg(const asu_msgs::OccupancyInfo& msg, OccupancyInfoData* out);

}  // namespace asu::occupancy::ros_conv
