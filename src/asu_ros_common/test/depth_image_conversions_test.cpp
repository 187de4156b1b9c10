// The depth decoder every node uses: REP-118 encodings, byte order, row padding, bad images.
#include "asu_ros_common/ros/depth_image_conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace asu::ros_common {
namespace {

constexpr bool kHostBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

// An image of w x h pixels of T (the values row-major), padding bytes after each row, in the
// given byte order.
template <typename T>
sensor_msgs::Image Encode(const std::string& encoding, int w, int h, const std::vector<T>& values,
                          bool big_endian, std::uint32_t padding = 0) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = w;
  m.height = h;
  m.is_bigendian = big_endian ? 1 : 0;
  m.step = w * sizeof(T) + padding;
  m.data.assign(static_cast<std::size_t>(m.step) * h, 0xAB);  // padding bytes are garbage
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint8_t* p = &m.data[v * m.step + u * sizeof(T)];
      std::memcpy(p, &values[v * w + u], sizeof(T));
      if (big_endian != kHostBigEndian) std::reverse(p, p + sizeof(T));
    }
  }
  return m;
}

// Same value, NaN matching NaN.
bool SameDepth(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(DepthImageFromMsg, Metres32FC1RoundTripInBothByteOrdersWithPadding) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> metres = {1.5f, NAN, 0.0f, -1.0f, 2.25f, inf, 0.001f, 7.0f};
  for (bool big : {false, true}) {
    DepthImage image;
    ASSERT_TRUE(DepthImageFromMsg(Encode("32FC1", 4, 2, metres, big, 12), &image).ok());
    EXPECT_EQ(image.width_px, 4);
    EXPECT_EQ(image.height_px, 2);
    ASSERT_EQ(image.depth_m.size(), metres.size());
    for (std::size_t i = 0; i < metres.size(); ++i) {
      EXPECT_TRUE(SameDepth(image.depth_m[i], metres[i])) << "big " << big << " pixel " << i;
    }
    // The view reads the same pixels, rows by step width_px.
    const DepthImageView view = image.view();
    EXPECT_EQ(view.size(), 8u);
    EXPECT_FLOAT_EQ(view.at(0, 1), 2.25f);
    EXPECT_FLOAT_EQ(view.row(1)[3], 7.0f);
  }
}

TEST(DepthImageFromMsg, Millimetres16UC1AndMono16AreTheSame) {
  const std::vector<std::uint16_t> mm = {2500, 0, 500, 65535, 1, 1000};
  for (bool big : {false, true}) {
    DepthImage a, b;
    ASSERT_TRUE(DepthImageFromMsg(Encode("16UC1", 3, 2, mm, big, 2), &a).ok());
    ASSERT_TRUE(DepthImageFromMsg(Encode("mono16", 3, 2, mm, big, 2), &b).ok());
    ASSERT_EQ(a.depth_m.size(), 6u);
    for (std::size_t i = 0; i < mm.size(); ++i) {
      EXPECT_TRUE(SameDepth(a.depth_m[i], b.depth_m[i])) << i;
      if (mm[i] == 0) {
        EXPECT_TRUE(std::isnan(a.depth_m[i])) << "0 mm is no return";
      } else {
        EXPECT_FLOAT_EQ(a.depth_m[i], 0.001f * mm[i]);
      }
    }
  }
}

TEST(DepthImageFromMsg, MetresThroughMillimetresAndBackWithinHalfAMillimetre) {
  std::vector<float> metres(40 * 30);
  for (std::size_t i = 0; i < metres.size(); ++i) metres[i] = 0.4f + 0.0037f * i;
  std::vector<std::uint16_t> mm(metres.size());
  for (std::size_t i = 0; i < metres.size(); ++i) {
    mm[i] = static_cast<std::uint16_t>(std::lround(metres[i] * 1000.0f));
  }
  DepthImage image;
  ASSERT_TRUE(DepthImageFromMsg(Encode("16UC1", 40, 30, mm, false), &image).ok());
  for (std::size_t i = 0; i < metres.size(); ++i) EXPECT_NEAR(image.depth_m[i], metres[i], 5.01e-4);
}

TEST(DepthImageFromMsg, BadImagesAreErrorsNamingTheEncodingAndLeaveTheImage) {
  DepthImage image;
  image.width_px = 1;
  image.height_px = 1;
  image.depth_m = {3.0f};
  const auto expect_error = [&image](const sensor_msgs::Image& m, const std::string& words) {
    const Status s = DepthImageFromMsg(m, &image);
    ASSERT_FALSE(s.ok()) << words;
    EXPECT_NE(s.message().find("'" + m.encoding + "'"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(words), std::string::npos) << s.message();
    EXPECT_EQ(image.width_px, 1);
    EXPECT_EQ(image.depth_m, std::vector<float>{3.0f});
  };
  const std::vector<float> four(4, 1.0f);
  expect_error(Encode("rgb8", 2, 2, std::vector<std::uint8_t>(4), false), "not supported");
  expect_error(Encode("8UC1", 2, 2, std::vector<std::uint8_t>(4), false), "not supported");
  expect_error(Encode("64FC1", 2, 2, std::vector<double>(4), false), "not supported");
  expect_error(Encode("32FC1", 0, 0, std::vector<float>(), false), "empty");
  sensor_msgs::Image small_step = Encode("32FC1", 2, 2, four, false);
  small_step.step = 4;
  expect_error(small_step, "step 4");
  sensor_msgs::Image short_data = Encode("16UC1", 2, 2, std::vector<std::uint16_t>(4, 9), false);
  short_data.data.resize(7);
  expect_error(short_data, "7 bytes");
  // A 16-bit step given to a float image: the rows are too short.
  sensor_msgs::Image mixed = Encode("16UC1", 2, 2, std::vector<std::uint16_t>(4, 9), false);
  mixed.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  expect_error(mixed, "step");
}

}  // namespace
}  // namespace asu::ros_common
