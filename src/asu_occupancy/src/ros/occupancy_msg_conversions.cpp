#include "asu_occupancy/ros/occupancy_msg_conversions.h"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>
#include <string>

#include "asu_occupancy/occupancy_entropy.h"
#include "asu_occupancy/octomap_io.h"
#include "asu_ros_common/ros/conversions.h"
#include "asu_ros_common/ros/depth_image_conversions.h"

namespace asu::occupancy::ros_conv {

Status FromDepthImage(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      DepthImage* pixels, DepthFrame* frame) {
  PinholeCamera camera;
  if (Status s = ros_common::CameraFromCameraInfo(info, &camera); !s.ok()) return s;
  if (image.width != info.width || image.height != info.height) {
    return Status::Error("depth image is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", camera_info " +
                         std::to_string(info.width) + "x" + std::to_string(info.height));
  }
  if (Status s = ros_common::DepthImageFromMsg(image, pixels); !s.ok()) return s;
  frame->camera = camera;
  frame->depth = pixels->view();
  return Status::Ok();
}

void ToOctomapMsg(const octomap::OcTree& tree, asu_msgs::Octomap* msg) {
  msg->binary = true;
  msg->id = kOcTreeTypeId;
  msg->resolution = tree.getResolution();
  const std::vector<signed char> bytes = SerializeBinary(tree);
  msg->data.assign(bytes.begin(), bytes.end());
}

Status FromOctomapMsg(const asu_msgs::Octomap& msg, std::unique_ptr<octomap::OcTree>* tree) {
  if (!msg.binary) return Status::Error("only binary octomaps are supported");
  if (msg.id != kOcTreeTypeId) return Status::Error("unsupported octree type '" + msg.id + "'");
  const std::vector<signed char> bytes(msg.data.begin(), msg.data.end());
  return DeserializeBinary(bytes, msg.resolution, tree);
}

void ToOccupancyGridMsg(const ObstacleGrid& grid, nav_msgs::OccupancyGrid* msg) {
  const GridGeometry& g = grid.geometry;
  msg->info.resolution = static_cast<float>(g.resolution_m);
  msg->info.width = static_cast<std::uint32_t>(g.width);
  msg->info.height = static_cast<std::uint32_t>(g.height);
  msg->info.origin.position.x = g.originXM();
  msg->info.origin.position.y = g.originYM();
  msg->info.origin.position.z = 0.0;
  msg->info.origin.orientation.x = msg->info.origin.orientation.y = 0.0;
  msg->info.origin.orientation.z = 0.0;
  msg->info.origin.orientation.w = 1.0;
  msg->data.assign(grid.cells.begin(), grid.cells.end());
}

ObstacleGrid FromOccupancyGridMsg(const nav_msgs::OccupancyGrid& msg) {
  ObstacleGrid grid;
  GridGeometry& g = grid.geometry;
  g.resolution_m = msg.info.resolution;
  g.width = static_cast<int>(msg.info.width);
  g.height = static_cast<int>(msg.info.height);
  g.min_ix = static_cast<int>(std::lround(msg.info.origin.position.x / g.resolution_m));
  g.min_iy = static_cast<int>(std::lround(msg.info.origin.position.y / g.resolution_m));
  grid.cells.assign(msg.data.begin(), msg.data.end());
  return grid;
}

void ToDistanceImageMsg(const DistanceField& field, sensor_msgs::Image* msg) {
  msg->encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  msg->width = static_cast<std::uint32_t>(field.geometry.width);
  msg->height = static_cast<std::uint32_t>(field.geometry.height);
  msg->step = msg->width * sizeof(float);
  msg->is_bigendian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__ ? 1 : 0;
  msg->data.resize(field.distance_m.size() * sizeof(float));
  if (!field.distance_m.empty()) {
    std::memcpy(msg->data.data(), field.distance_m.data(), msg->data.size());
  }
}

void ToVoxelCloudMsg(const std::vector<VoxelIndex>& voxels, double voxel_size_m,
                     sensor_msgs::PointCloud2* msg) {
  sensor_msgs::PointCloud2Modifier modifier(*msg);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(voxels.size());
  msg->height = 1;
  msg->width = static_cast<std::uint32_t>(voxels.size());
  msg->is_dense = true;
  sensor_msgs::PointCloud2Iterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
  for (const VoxelIndex& v : voxels) {
    const Eigen::Vector3d c = VoxelCenter(v, voxel_size_m);
    *x = static_cast<float>(c.x());
    *y = static_cast<float>(c.y());
    *z = static_cast<float>(c.z());
    ++x;
    ++y;
    ++z;
  }
}

void ToOccupancyInfoMsg(const CoarseInfoLayer& layer, const OccupancyConfig& config,
                        asu_msgs::OccupancyInfo* msg) {
  msg->voxel_size_m = config.voxel_size_m;
  msg->cell_voxels = static_cast<std::uint16_t>(layer.cellVoxels());
  msg->unknown_voxel_gain_nats = UnknownVoxelGainNats(config);
  const auto cells = layer.sortedCells();
  msg->cells.clear();
  msg->known.clear();
  msg->occupied.clear();
  msg->frontier.clear();
  msg->geometry_info_nats.clear();
  msg->cells.reserve(3 * cells.size());
  msg->known.reserve(cells.size());
  msg->occupied.reserve(cells.size());
  msg->frontier.reserve(cells.size());
  msg->geometry_info_nats.reserve(cells.size());
  for (const auto& [index, cell] : cells) {
    msg->cells.insert(msg->cells.end(), {index.x(), index.y(), index.z()});
    msg->known.push_back(cell.known);
    msg->occupied.push_back(cell.occupied);
    msg->frontier.push_back(cell.frontier);
    msg->geometry_info_nats.push_back(cell.geometry_info_nats);
  }
}

Status FromOccupancyInfoMsg(const asu_msgs::OccupancyInfo& msg, OccupancyInfoData* out) {
  if (!(std::isfinite(msg.voxel_size_m) && msg.voxel_size_m > 0.0)) {
    return Status::Error("occupancy info: voxel_size_m must be positive and finite");
  }
  if (msg.cell_voxels == 0) return Status::Error("occupancy info: cell_voxels is 0");
  if (!(std::isfinite(msg.unknown_voxel_gain_nats) && msg.unknown_voxel_gain_nats >= 0.0)) {
    return Status::Error("occupancy info: unknown_voxel_gain_nats must be finite and >= 0");
  }
  if (msg.cells.size() % 3 != 0) {
    return Status::Error("occupancy info: cells holds " + std::to_string(msg.cells.size()) +
                         " values, not x, y, z triples");
  }
  const std::size_t n = msg.cells.size() / 3;
  if (msg.known.size() != n || msg.occupied.size() != n || msg.frontier.size() != n ||
      msg.geometry_info_nats.size() != n) {
    return Status::Error("occupancy info: " + std::to_string(n) +
                         " cells but known, occupied, frontier, geometry_info_nats hold " +
                         std::to_string(msg.known.size()) + ", " +
                         std::to_string(msg.occupied.size()) + ", " +
                         std::to_string(msg.frontier.size()) + ", " +
                         std::to_string(msg.geometry_info_nats.size()) + " values");
  }
  const int volume = int(msg.cell_voxels) * msg.cell_voxels * msg.cell_voxels;
  OccupancyInfoData data;
  data.voxel_size_m = msg.voxel_size_m;
  data.cell_voxels = msg.cell_voxels;
  data.unknown_voxel_gain_nats = msg.unknown_voxel_gain_nats;
  data.cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    CoarseInfoLayer::Cell cell;
    cell.known = msg.known[i];
    cell.occupied = msg.occupied[i];
    cell.frontier = msg.frontier[i];
    cell.geometry_info_nats = msg.geometry_info_nats[i];
    if (!(std::isfinite(cell.geometry_info_nats) && cell.geometry_info_nats >= 0.0f)) {
      return Status::Error("occupancy info: cell " + std::to_string(i) +
                           " has a non-finite or negative geometry_info_nats");
    }
    // Frontier voxels are free: occupied and frontier voxels are disjoint known voxels.
    if (cell.known > volume || cell.occupied + cell.frontier > cell.known) {
      return Status::Error("occupancy info: cell " + std::to_string(i) + " counts known " +
                           std::to_string(cell.known) + ", occupied " +
                           std::to_string(cell.occupied) + ", frontier " +
                           std::to_string(cell.frontier) + " (cell of " + std::to_string(volume) +
                           " voxels)");
    }
    data.cells.emplace_back(
        Eigen::Vector3i(msg.cells[3 * i], msg.cells[3 * i + 1], msg.cells[3 * i + 2]), cell);
  }
  *out = std::move(data);
  return Status::Ok();
}

}  // namespace asu::occupancy::ros_conv
