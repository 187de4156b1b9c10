#include "asu_recordings/ros/labelled_cloud_msg.h"

#include <sensor_msgs/PointField.h>

#include <cstring>

namespace asu::recordings::ros_conv {
namespace {

bool FindField(const sensor_msgs::PointCloud2& msg, const std::string& name, std::uint8_t type,
               std::uint32_t* offset) {
  for (const sensor_msgs::PointField& f : msg.fields) {
    if (f.name == name && f.datatype == type && f.count >= 1) {
      *offset = f.offset;
      return true;
    }
  }
  return false;
}

}  // namespace

Status FromSemanticCloudMsg(const sensor_msgs::PointCloud2& msg,
                            std::vector<LabelledPoint>* points) {
  using sensor_msgs::PointField;
  std::uint32_t ox = 0, oy = 0, oz = 0, orgb = 0, olabel = 0, oconf = 0;
  if (!FindField(msg, "x", PointField::FLOAT32, &ox) ||
      !FindField(msg, "y", PointField::FLOAT32, &oy) ||
      !FindField(msg, "z", PointField::FLOAT32, &oz) ||
      !FindField(msg, "rgb", PointField::FLOAT32, &orgb) ||
      !FindField(msg, "label", PointField::UINT32, &olabel) ||
      !FindField(msg, "confidence", PointField::FLOAT32, &oconf)) {
    return Status::Error(
        "semantic cloud: needs float32 x, y, z, rgb, confidence and uint32 label fields");
  }
  if (msg.is_bigendian) return Status::Error("semantic cloud: big-endian data is not supported");
  const std::size_t n = static_cast<std::size_t>(msg.width) * msg.height;
  for (std::uint32_t o : {ox, oy, oz, orgb, olabel, oconf}) {
    if (o + 4 > msg.point_step)
      return Status::Error("semantic cloud: a field lies beyond point_step");
  }
  if (msg.height > 1 && msg.row_step < msg.width * msg.point_step) {
    return Status::Error("semantic cloud: row_step shorter than a row of points");
  }
  const std::size_t row_step = msg.height > 1 ? msg.row_step : msg.width * msg.point_step;
  if (msg.data.size() < row_step * msg.height) {
    return Status::Error("semantic cloud: " + std::to_string(msg.data.size()) + " data bytes for " +
                         std::to_string(n) + " points");
  }
  std::vector<LabelledPoint> out(n);
  for (std::uint32_t r = 0; r < msg.height; ++r) {
    for (std::uint32_t c = 0; c < msg.width; ++c) {
      const std::uint8_t* b = &msg.data[r * row_step + c * msg.point_step];
      LabelledPoint& p = out[static_cast<std::size_t>(r) * msg.width + c];
      std::uint32_t rgb = 0, label = 0;
      std::memcpy(&p.x_m, b + ox, 4);
      std::memcpy(&p.y_m, b + oy, 4);
      std::memcpy(&p.z_m, b + oz, 4);
      std::memcpy(&rgb, b + orgb, 4);
      std::memcpy(&label, b + olabel, 4);
      std::memcpy(&p.confidence, b + oconf, 4);
      p.rgb = {static_cast<std::uint8_t>(rgb >> 16), static_cast<std::uint8_t>(rgb >> 8),
               static_cast<std::uint8_t>(rgb)};
      p.label = static_cast<ClassId>(label < 65535 ? label : 65535);
    }
  }
  *points = std::move(out);
  return Status::Ok();
}

}  // namespace asu::recordings::ros_conv
