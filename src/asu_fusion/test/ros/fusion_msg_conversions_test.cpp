// Message conversions of the fusion node (no roscore needed).
#include "asu_fusion/ros/fusion_msg_conversions.h"

#include <gtest/gtest.h>

#include "asu_ros_common/ros/conversions.h"
#include <pcl_conversions/pcl_conversions.h>

#include <cmath>
#include <cstring>

#include "asu_fusion/surface_points.h"

namespace asu::fusion {
namespace {

sensor_msgs::Image MakeImage(const std::string& encoding, std::uint32_t w, std::uint32_t h,
                             std::uint32_t bytes_per_pixel, std::uint32_t padding = 0) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = w;
  m.height = h;
  m.step = w * bytes_per_pixel + padding;
  m.data.assign(static_cast<std::size_t>(m.step) * h, 0);
  return m;
}

// Depth images: asu_ros_common's depth_image_conversions_test.cpp.

TEST(FusionMsgConversions, BadColourImagesAreErrorsNamingTheProblem) {
  std::vector<std::uint8_t> rgb;
  const Status enc = ColorFromImageMsg(MakeImage("mono8", 2, 2, 1), &rgb);
  ASSERT_FALSE(enc.ok());
  EXPECT_NE(enc.message().find("mono8"), std::string::npos);
  sensor_msgs::Image short_data = MakeImage("rgb8", 4, 4, 3);
  short_data.data.resize(10);
  EXPECT_FALSE(ColorFromImageMsg(short_data, &rgb).ok());
  sensor_msgs::Image small_step = MakeImage("bgr8", 4, 4, 3);
  small_step.step = 8;
  EXPECT_FALSE(ColorFromImageMsg(small_step, &rgb).ok());
  EXPECT_FALSE(ColorFromImageMsg(MakeImage("rgb8", 0, 0, 3), &rgb).ok());
}

TEST(FusionMsgConversions, ColourBgrIsSwappedToRgb) {
  sensor_msgs::Image m = MakeImage("bgr8", 1, 1, 3);
  m.data = {10, 20, 30};
  std::vector<std::uint8_t> rgb;
  ASSERT_TRUE(ColorFromImageMsg(m, &rgb).ok());
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{30, 20, 10}));
  m.encoding = "rgb8";
  ASSERT_TRUE(ColorFromImageMsg(m, &rgb).ok());
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{10, 20, 30}));
}

TEST(FusionMsgConversions, CameraInfo) {
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {525.0, 0.0, 319.5, 0.0, 524.0, 239.5, 0.0, 0.0, 1.0};
  PinholeCamera c;
  ASSERT_TRUE(ros_common::CameraFromCameraInfo(info, &c).ok());
  EXPECT_EQ(c.width_px, 640);
  EXPECT_DOUBLE_EQ(c.fy_px, 524.0);
  EXPECT_DOUBLE_EQ(c.cy_px, 239.5);
  info.K[0] = 0.0;
  EXPECT_FALSE(ros_common::CameraFromCameraInfo(info, &c).ok());
}

TEST(FusionMsgConversions, TsdfBlockRoundTrip) {
  TsdfBlock b(BlockIndex(-3, 4, 7), 8);
  for (int i = 0; i < 512; ++i) {
    b.tsdf_m[i] = 0.001f * i - 0.2f;
    b.weight[i] = static_cast<float>(i % 9);
    b.rgb[3 * i] = static_cast<std::uint8_t>(i);
  }
  asu_msgs::TsdfBlock msg;
  ToTsdfBlockMsg(b, &msg);
  EXPECT_EQ(msg.index[0], -3);
  TsdfBlock back(BlockIndex(0, 0, 0), 8);
  ASSERT_TRUE(FromTsdfBlockMsg(msg, 8, &back).ok());
  EXPECT_TRUE(back == b);
  EXPECT_FALSE(FromTsdfBlockMsg(msg, 4, &back).ok());
  EXPECT_TRUE(back == b);  // unchanged on error
}

TEST(FusionMsgConversions, TsdfBlocksMessageCarriesGeometryAndBlocks) {
  TsdfVolume volume(TsdfConfig::ForVoxelSize(0.02));
  volume.allocateBlock(BlockIndex(1, 2, 3))->weight[5] = 2.0f;
  std_msgs::Header header;
  header.frame_id = "map";
  asu_msgs::TsdfBlocks msg;
  ToTsdfBlocksMsg(volume, {BlockIndex(1, 2, 3), BlockIndex(9, 9, 9)}, false, 17, header, &msg);
  EXPECT_DOUBLE_EQ(msg.voxel_size_m, 0.02);
  EXPECT_DOUBLE_EQ(msg.truncation_distance_m, 0.06);
  EXPECT_EQ(msg.block_size_voxels, 8);
  EXPECT_EQ(msg.integration_count, 17u);
  ASSERT_EQ(msg.blocks.size(), 1u);  // the absent block is skipped
  EXPECT_FLOAT_EQ(msg.blocks[0].weight[5], 2.0f);
}

TEST(FusionMsgConversions, MeshMarkerAndSurfaceCloud) {
  TriangleMesh mesh;
  mesh.vertices_m = {{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.5f}};
  mesh.colors_rgb = {{{255, 0, 0}}, {{0, 255, 0}}, {{0, 0, 51}}};
  mesh.triangles = {{{0, 1, 2}}};
  std_msgs::Header header;
  header.frame_id = "map";
  visualization_msgs::Marker marker;
  ToMeshMarker(mesh, header, &marker);
  EXPECT_EQ(marker.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_EQ(marker.header.frame_id, "map");
  ASSERT_EQ(marker.points.size(), 3u);
  ASSERT_EQ(marker.colors.size(), 3u);
  EXPECT_DOUBLE_EQ(marker.points[2].z, 0.5);
  EXPECT_FLOAT_EQ(marker.colors[2].b, 0.2f);
  sensor_msgs::PointCloud2 cloud_msg;
  ToSurfaceCloudMsg(mesh, header, &cloud_msg);
  EXPECT_EQ(cloud_msg.header.frame_id, "map");
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::fromROSMsg(cloud_msg, cloud);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_FLOAT_EQ(cloud[2].z, 0.5f);
  EXPECT_EQ(cloud[1].g, 255);
}

TEST(FusionMsgConversions, TransformToIsometry) {
  geometry_msgs::Transform t;
  t.translation.x = 1.0;
  t.rotation.z = std::sin(0.25);
  t.rotation.w = std::cos(0.25);
  const Isometry3d T = ros_common::IsometryFromTransformMsg(t);
  EXPECT_NEAR(YawOf(T), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(T.translation().x(), 1.0);
}

}  // namespace
}  // namespace asu::fusion
