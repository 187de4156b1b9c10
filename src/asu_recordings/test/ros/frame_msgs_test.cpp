#include "asu_recordings/ros/frame_msgs.h"

#include <gtest/gtest.h>
#include <sensor_msgs/PointField.h>

#include <cstring>
#include <limits>

#include "asu_recordings/ros/labelled_cloud_msg.h"
#include "asu_recordings/ros/player_params.h"
#include "asu_ros_common/ros/conversions.h"

namespace asu::recordings {
namespace {

cv::Mat SomeDepth() {
  cv::Mat d(2, 3, CV_32FC1);
  d.at<float>(0, 0) = 1.2344f;
  d.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
  d.at<float>(0, 2) = 70.0f;  // beyond 16 bits of millimetres
  d.at<float>(1, 0) = 0.5f;
  d.at<float>(1, 1) = 4.0006f;
  d.at<float>(1, 2) = -1.0f;
  return d;
}

TEST(DepthImageMsg, SixteenBitMillimetresWithZeroForNone) {
  sensor_msgs::Image msg;
  ASSERT_TRUE(ros_conv::ToDepthImageMsg(SomeDepth(), "16UC1", &msg).ok());
  EXPECT_EQ(msg.encoding, "16UC1");
  EXPECT_EQ(msg.step, 6u);
  ASSERT_EQ(msg.data.size(), 12u);
  std::uint16_t v[6];
  std::memcpy(v, msg.data.data(), 12);
  EXPECT_EQ(v[0], 1234);
  EXPECT_EQ(v[1], 0);
  EXPECT_EQ(v[2], 0);
  EXPECT_EQ(v[3], 500);
  EXPECT_EQ(v[4], 4001);
  EXPECT_EQ(v[5], 0);
}

TEST(DepthImageMsg, FloatMetresCopied) {
  sensor_msgs::Image msg;
  ASSERT_TRUE(ros_conv::ToDepthImageMsg(SomeDepth(), "32FC1", &msg).ok());
  EXPECT_EQ(msg.encoding, "32FC1");
  EXPECT_EQ(msg.step, 12u);
  float v[6];
  std::memcpy(v, msg.data.data(), 24);
  EXPECT_FLOAT_EQ(v[0], 1.2344f);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_FLOAT_EQ(v[4], 4.0006f);
  EXPECT_FALSE(ros_conv::ToDepthImageMsg(SomeDepth(), "mono16", &msg).ok());
}

TEST(FrameMessages, StampsFramesPoseAndIntrinsics) {
  PreparedRecording rec;
  rec.camera.width_px = 3;
  rec.camera.height_px = 2;
  rec.camera.fx_px = 100.0;
  rec.T_map_world = MakeIsometryRpy(Vector3d(0, 0, 1.5), 0.3, 0, 0);
  PlayerConfig config;
  RgbdFrame f;
  f.stamp_s = 1305031102.175304;
  f.depth_m = SomeDepth();
  f.rgb = cv::Mat(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  f.T_world_camera = MakeIsometryRpy(Vector3d(1, 2, 3), 0, 0.2, 1.0);
  f.has_pose = true;
  ros_conv::FrameMessages m;
  ASSERT_TRUE(ros_conv::MakeFrameMessages(f, rec, config, &m).ok());
  EXPECT_EQ(m.depth.header.frame_id, "camera_optical_frame");
  EXPECT_EQ(m.T_map_camera.header.frame_id, "map");
  EXPECT_EQ(m.T_map_camera.child_frame_id, "camera_optical_frame");
  EXPECT_EQ(m.rgb.encoding, "rgb8");
  EXPECT_EQ(m.rgb.data[0], 10);
  EXPECT_EQ(m.rgb.data[2], 30);
  EXPECT_NEAR(m.depth.header.stamp.toSec(), f.stamp_s, 1e-6);
  EXPECT_EQ(m.depth.header.stamp, m.T_map_camera.header.stamp);
  EXPECT_EQ(m.rgb_info.header.stamp, m.depth.header.stamp);
  EXPECT_DOUBLE_EQ(m.rgb_info.K[0], 100.0);
  EXPECT_EQ(m.depth_info.width, 3u);
  const Isometry3d T = ros_common::IsometryFromTransformMsg(m.T_map_camera.transform);
  EXPECT_TRUE(T.isApprox(rec.T_map_world * f.T_world_camera, 1e-9));
  // A frame of another size than the recording's is refused, naming the file.
  f.depth_m = cv::Mat(4, 4, CV_32FC1, cv::Scalar(1.0));
  f.depth_path = "/data/depth/7.png";
  const Status s = ros_conv::MakeFrameMessages(f, rec, config, &m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/data/depth/7.png"), std::string::npos);
}

sensor_msgs::PointCloud2 SemanticCloud(int n) {
  sensor_msgs::PointCloud2 msg;
  const char* names[] = {"x", "y", "z", "rgb", "label", "confidence"};
  for (int i = 0; i < 6; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = i == 4 ? sensor_msgs::PointField::UINT32 : sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.height = 1;
  msg.width = n;
  msg.point_step = 24;
  msg.row_step = 24 * n;
  msg.data.resize(24 * n);
  for (int i = 0; i < n; ++i) {
    const float xyz[3] = {0.025f + i, -1.0f, 0.5f}, conf = 0.75f;
    std::uint32_t rgb = 0x00112233, label = 8;
    std::uint8_t* b = &msg.data[24 * i];
    std::memcpy(b, xyz, 12);
    float rgb_f;
    std::memcpy(&rgb_f, &rgb, 4);
    std::memcpy(b + 12, &rgb_f, 4);
    std::memcpy(b + 16, &label, 4);
    std::memcpy(b + 20, &conf, 4);
  }
  return msg;
}

TEST(SemanticCloudMsg, DecodesTheSemanticNodesLayout) {
  std::vector<LabelledPoint> pts;
  ASSERT_TRUE(ros_conv::FromSemanticCloudMsg(SemanticCloud(3), &pts).ok());
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_FLOAT_EQ(pts[2].x_m, 2.025f);
  EXPECT_EQ(pts[1].label, 8);
  EXPECT_EQ(pts[0].rgb[0], 0x11);
  EXPECT_EQ(pts[0].rgb[2], 0x33);
  EXPECT_FLOAT_EQ(pts[0].confidence, 0.75f);
}

TEST(SemanticCloudMsg, MissingFieldOrShortDataIsAnError) {
  std::vector<LabelledPoint> pts;
  sensor_msgs::PointCloud2 msg = SemanticCloud(3);
  msg.data.resize(50);
  EXPECT_FALSE(ros_conv::FromSemanticCloudMsg(msg, &pts).ok());
  msg = SemanticCloud(3);
  msg.fields[4].name = "class";
  const Status s = ros_conv::FromSemanticCloudMsg(msg, &pts);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("label"), std::string::npos);
}

TEST(PlayerArgs, CommandLineModeNeedsAFolderAndABag) {
  PlayerConfig c;
  std::string bag;
  ASSERT_TRUE(
      ParsePlayerArgs({"/data/seq", "--bag", "/tmp/o.bag", "--format", "tum", "--max-frames", "5",
                       "--no-floor-fit", "--no-wall-alignment", "--T-map-world", "0 0 1 0 0 0 1"},
                      &c, &bag)
          .ok());
  EXPECT_FALSE(c.align_walls);
  EXPECT_EQ(c.directory, "/data/seq");
  EXPECT_EQ(bag, "/tmp/o.bag");
  EXPECT_EQ(c.max_frames, 5);
  EXPECT_FALSE(c.fit_floor);
  EXPECT_EQ(c.T_map_world.size(), 7u);
  auto parse = [](const std::vector<std::string>& args) {
    PlayerConfig d;
    std::string b;
    return ParsePlayerArgs(args, &d, &b);
  };
  EXPECT_FALSE(parse({"/data/seq"}).ok());
  EXPECT_FALSE(parse({"/data/seq", "--bag", "o.bag", "--speed", "2"}).ok());
  EXPECT_FALSE(parse({"/data/seq", "--bag"}).ok());
  EXPECT_FALSE(parse({"/data/seq", "/data/other", "--bag", "o.bag"}).ok());
  const Status s = parse({"/data/seq", "--bag", "o.bag", "--max-frames", "x"});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--max-frames"), std::string::npos);
}

}  // namespace
}  // namespace asu::recordings
