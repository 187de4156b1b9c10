#include "asu_ros_common/ros/depth_image_conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace asu::ros_common {
namespace {

constexpr bool kHostBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

// The pixel at p as T, its bytes reversed when the image's byte order is not the host's.
template <typename T>
T ReadPixel(const std::uint8_t* p, bool swap) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

Status DepthImageFromMsg(const sensor_msgs::Image& msg, DepthImage* image) {
  namespace enc = sensor_msgs::image_encodings;
  const bool metres = msg.encoding == enc::TYPE_32FC1;
  const bool millimetres = msg.encoding == enc::TYPE_16UC1 || msg.encoding == enc::MONO16;
  const std::string what = "depth image '" + msg.encoding + "'";
  if (!metres && !millimetres) {
    return Status::Error(what + ": encoding not supported (32FC1 metres, 16UC1 or mono16 "
                         "millimetres)");
  }
  if (msg.width == 0 || msg.height == 0) return Status::Error(what + " is empty");
  const std::size_t pixel_bytes = metres ? sizeof(float) : sizeof(std::uint16_t);
  if (msg.step < msg.width * pixel_bytes) {
    return Status::Error(what + ": step " + std::to_string(msg.step) + " is shorter than width " +
                         std::to_string(msg.width) + " x " + std::to_string(pixel_bytes) +
                         " bytes");
  }
  const std::size_t needed = static_cast<std::size_t>(msg.step) * msg.height;
  if (msg.data.size() < needed) {
    return Status::Error(what + ": data holds " + std::to_string(msg.data.size()) +
                         " bytes, step x height is " + std::to_string(needed));
  }
  const bool swap = (msg.is_bigendian != 0) != kHostBigEndian;
  image->width_px = static_cast<int>(msg.width);
  image->height_px = static_cast<int>(msg.height);
  image->depth_m.resize(static_cast<std::size_t>(msg.width) * msg.height);
  for (std::uint32_t v = 0; v < msg.height; ++v) {
    const std::uint8_t* in = msg.data.data() + static_cast<std::size_t>(v) * msg.step;
    float* out = image->depth_m.data() + static_cast<std::size_t>(v) * msg.width;
    if (metres && !swap) {
      std::memcpy(out, in, msg.width * sizeof(float));
    } else if (metres) {
      for (std::uint32_t u = 0; u < msg.width; ++u) out[u] = ReadPixel<float>(in + 4 * u, true);
    } else {
      for (std::uint32_t u = 0; u < msg.width; ++u) {
        const std::uint16_t mm = ReadPixel<std::uint16_t>(in + 2 * u, swap);
        out[u] = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.001f * mm;
      }
    }
  }
  return Status::Ok();
}

}  // namespace asu::ros_common
