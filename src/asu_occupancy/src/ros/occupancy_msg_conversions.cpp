#include "asu_occupancy/ros/occupancy_msg_conversions.h"

#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "asu_occupancy/occupancy_entropy.h"
#include "asu_occupancy/octomap_io.h"
#include "asu_ros_common/ros/conversions.h"

namespace asu::occupancy::ros_conv {
namespace {

bool HostIsBigEndian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

// Reads pixel (u, v) of a row-major image as T, swapping bytes when the image's endianness
// differs from the host's.
template <typename T>
T ReadPixel(const sensor_msgs::Image& image, int u, int v, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, image.data.data() + static_cast<std::size_t>(v) * image.step + u * sizeof(T),
              sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

Status FromDepthImage(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      DepthFrame* frame) {
  namespace enc = sensor_msgs::image_encodings;
  const bool metres = image.encoding == enc::TYPE_32FC1;
  const bool millimetres = image.encoding == enc::TYPE_16UC1 || image.encoding == enc::MONO16;
  if (!metres && !millimetres) {
    return Status::Error("unsupported depth encoding '" + image.encoding +
                         "' (32FC1 metres or 16UC1 millimetres)");
  }
  PinholeCamera camera;
  if (Status s = ros_common::CameraFromCameraInfo(info, &camera); !s.ok()) return s;
  if (image.width != info.width || image.height != info.height) {
    return Status::Error("depth image is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", camera_info " +
                         std::to_string(info.width) + "x" + std::to_string(info.height));
  }
  const std::size_t pixel_bytes = metres ? 4 : 2;
  if (image.step < image.width * pixel_bytes ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    return Status::Error("depth image data is truncated (step " + std::to_string(image.step) +
                         ", " + std::to_string(image.data.size()) + " bytes)");
  }
  const bool swap = (image.is_bigendian != 0) != HostIsBigEndian();
  frame->camera = camera;
  frame->depth_m.resize(static_cast<std::size_t>(image.width) * image.height);
  float* out = frame->depth_m.data();
  if (metres && !swap) {
    for (std::uint32_t v = 0; v < image.height; ++v, out += image.width) {
      std::memcpy(out, image.data.data() + static_cast<std::size_t>(v) * image.step,
                  image.width * sizeof(float));
    }
    return Status::Ok();
  }
  for (int v = 0; v < static_cast<int>(image.height); ++v) {
    for (int u = 0; u < static_cast<int>(image.width); ++u) {
      if (metres) {
        *out++ = ReadPixel<float>(image, u, v, swap);
      } else {
        const std::uint16_t mm = ReadPixel<std::uint16_t>(image, u, v, swap);
        *out++ = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : mm * 0.001f;
      }
    }
  }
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
  msg->is_bigendian = HostIsBigEndian();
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
