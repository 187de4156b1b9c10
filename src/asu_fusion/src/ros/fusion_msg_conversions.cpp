#include "asu_fusion/ros/fusion_msg_conversions.h"

#include <pcl_conversions/pcl_conversions.h>

#include <cmath>
#include <cstring>
#include <string>

#include "asu_fusion/surface_points.h"

namespace asu::fusion {
namespace {

// Checks that the image holds width x height pixels of bytes_per_pixel with its step.
Status CheckLayout(const sensor_msgs::Image& msg, std::size_t bytes_per_pixel) {
  if (msg.width == 0 || msg.height == 0)
    return Status::Error("image '" + msg.encoding + "' is empty");
  if (msg.step < msg.width * bytes_per_pixel) {
    return Status::Error("image step " + std::to_string(msg.step) + " is smaller than width " +
                         std::to_string(msg.width) + " x " + std::to_string(bytes_per_pixel) +
                         " bytes");
  }
  if (msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height) {
    return Status::Error("image data holds " + std::to_string(msg.data.size()) +
                         " bytes, step x height is " +
                         std::to_string(static_cast<std::size_t>(msg.step) * msg.height));
  }
  return Status::Ok();
}

}  // namespace

Status ColorFromImageMsg(const sensor_msgs::Image& msg, std::vector<std::uint8_t>* rgb) {
  const bool is_rgb = msg.encoding == "rgb8";
  if (!is_rgb && msg.encoding != "bgr8") {
    return Status::Error("colour encoding '" + msg.encoding + "' is not supported (rgb8, bgr8)");
  }
  if (Status s = CheckLayout(msg, 3); !s.ok()) return Status::Error("colour " + s.message());
  rgb->resize(3 * static_cast<std::size_t>(msg.width) * msg.height);
  for (std::uint32_t v = 0; v < msg.height; ++v) {
    const std::uint8_t* row = msg.data.data() + static_cast<std::size_t>(v) * msg.step;
    std::uint8_t* out = rgb->data() + 3 * static_cast<std::size_t>(v) * msg.width;
    if (is_rgb) {
      std::memcpy(out, row, 3 * msg.width);
    } else {
      for (std::uint32_t u = 0; u < msg.width; ++u) {
        out[3 * u] = row[3 * u + 2];
        out[3 * u + 1] = row[3 * u + 1];
        out[3 * u + 2] = row[3 * u];
      }
    }
  }
  return Status::Ok();
}

void ToTsdfBlockMsg(const TsdfBlock& block, asu_msgs::TsdfBlock* msg) {
  msg->index = {block.index.x(), block.index.y(), block.index.z()};
  msg->tsdf_m = block.tsdf_m;
  msg->weight = block.weight;
  msg->rgb = block.rgb;
}

Status FromTsdfBlockMsg(const asu_msgs::TsdfBlock& msg, int block_size_voxels, TsdfBlock* block) {
  const std::size_t n =
      static_cast<std::size_t>(block_size_voxels) * block_size_voxels * block_size_voxels;
  if (msg.tsdf_m.size() != n || msg.weight.size() != n || msg.rgb.size() != 3 * n) {
    return Status::Error("TsdfBlock arrays hold " + std::to_string(msg.tsdf_m.size()) + "/" +
                         std::to_string(msg.weight.size()) + "/" + std::to_string(msg.rgb.size()) +
                         " values, expected " + std::to_string(n) + "/" + std::to_string(n) + "/" +
                         std::to_string(3 * n));
  }
  TsdfBlock b(BlockIndex(msg.index[0], msg.index[1], msg.index[2]), block_size_voxels);
  b.tsdf_m = msg.tsdf_m;
  b.weight = msg.weight;
  b.rgb = msg.rgb;
  *block = std::move(b);
  return Status::Ok();
}

void ToTsdfBlocksMsg(const TsdfVolume& volume, const std::vector<BlockIndex>& blocks,
                     bool full_volume, std::uint64_t integration_count,
                     const std_msgs::Header& header, asu_msgs::TsdfBlocks* msg) {
  const TsdfConfig& c = volume.config();
  msg->header = header;
  msg->voxel_size_m = c.voxel_size_m;
  msg->block_size_voxels = static_cast<std::uint16_t>(c.block_size_voxels);
  msg->truncation_distance_m = c.truncation_distance_m;
  msg->integration_count = integration_count;
  msg->full_volume = full_volume;
  msg->blocks.clear();
  msg->blocks.reserve(blocks.size());
  for (const BlockIndex& index : blocks) {
    const TsdfBlock* b = volume.findBlock(index);
    if (!b) continue;
    msg->blocks.emplace_back();
    ToTsdfBlockMsg(*b, &msg->blocks.back());
  }
}

void ToMeshMarker(const TriangleMesh& mesh, const std_msgs::Header& header,
                  visualization_msgs::Marker* marker) {
  marker->header = header;
  marker->ns = "tsdf_mesh";
  marker->id = 0;
  marker->type = visualization_msgs::Marker::TRIANGLE_LIST;
  marker->action = visualization_msgs::Marker::ADD;
  marker->pose.orientation.w = 1.0;
  marker->scale.x = marker->scale.y = marker->scale.z = 1.0;
  marker->color.r = marker->color.g = marker->color.b = marker->color.a = 1.0f;
  marker->points.resize(3 * mesh.triangles.size());
  marker->colors.resize(3 * mesh.triangles.size());
  std::size_t i = 0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k, ++i) {
      const Eigen::Vector3f& v = mesh.vertices_m[t[k]];
      marker->points[i].x = v.x();
      marker->points[i].y = v.y();
      marker->points[i].z = v.z();
      const auto& c = mesh.colors_rgb[t[k]];
      marker->colors[i].r = c[0] / 255.0f;
      marker->colors[i].g = c[1] / 255.0f;
      marker->colors[i].b = c[2] / 255.0f;
      marker->colors[i].a = 1.0f;
    }
  }
}

void ToSurfaceCloudMsg(const TriangleMesh& mesh, const std_msgs::Header& header,
                       sensor_msgs::PointCloud2* msg) {
  pcl::toROSMsg(SurfacePointCloud(mesh), *msg);
  msg->header = header;
}

}  // namespace asu::fusion
