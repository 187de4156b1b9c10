#include "asu_occupancy/ros/occupancy_msg_conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <cstring>

#include "../same_occupancy.h"
#include "asu_occupancy/occupancy_map.h"
#include "asu_ros_common/ros/conversions.h"

namespace asu::occupancy {
namespace {

sensor_msgs::CameraInfo Info(int w, int h) {
  sensor_msgs::CameraInfo info;
  info.width = w;
  info.height = h;
  info.K = {100.0, 0.0, 0.5 * w - 0.5, 0.0, 100.0, 0.5 * h - 0.5, 0.0, 0.0, 1.0};
  return info;
}

sensor_msgs::Image DepthImage32(const std::vector<float>& depths, int w, int h) {
  sensor_msgs::Image img;
  img.width = w;
  img.height = h;
  img.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  img.step = w * 4;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(depths.data());
  img.data.assign(bytes, bytes + depths.size() * sizeof(float));
  return img;
}

TEST(DepthImageConversion, Accepts32FC1And16UC1) {
  DepthImage pixels;
  DepthFrame frame;
  ASSERT_TRUE(ros_conv::FromDepthImage(DepthImage32({1.5f, NAN, 2.0f, 0.0f, 3.0f, 4.0f}, 3, 2),
                                       Info(3, 2), &pixels, &frame)
                  .ok());
  ASSERT_EQ(frame.depth.size(), 6u);
  EXPECT_EQ(frame.depth.depth_m, pixels.depth_m.data());  // the frame views the decoded pixels
  EXPECT_FLOAT_EQ(frame.depth.at(0, 0), 1.5f);
  EXPECT_TRUE(std::isnan(frame.depth.at(1, 0)));
  EXPECT_FLOAT_EQ(frame.depth.at(1, 1), 3.0f);
  EXPECT_EQ(frame.camera.width_px, 3);
  EXPECT_DOUBLE_EQ(frame.camera.fx_px, 100.0);
  EXPECT_DOUBLE_EQ(frame.camera.cx_px, 1.0);

  sensor_msgs::Image mm;
  mm.width = 2;
  mm.height = 1;
  mm.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  mm.step = 6;  // padded rows
  mm.is_bigendian = 1;
  mm.data = {0x05, 0xDC, 0x00, 0x00, 0xFF, 0xFF};  // 1500 mm, 0 (no return), padding
  ASSERT_TRUE(ros_conv::FromDepthImage(mm, Info(2, 1), &pixels, &frame).ok());
  EXPECT_FLOAT_EQ(frame.depth.at(0, 0), 1.5f);
  EXPECT_TRUE(std::isnan(frame.depth.at(1, 0)));
  // mono16 is 16UC1 under another name.
  mm.encoding = sensor_msgs::image_encodings::MONO16;
  ASSERT_TRUE(ros_conv::FromDepthImage(mm, Info(2, 1), &pixels, &frame).ok());
  EXPECT_FLOAT_EQ(frame.depth.at(0, 0), 1.5f);
}

TEST(DepthImageConversion, RejectsBadImages) {
  DepthImage pixels;
  DepthFrame frame;
  sensor_msgs::Image img = DepthImage32(std::vector<float>(6, 1.0f), 3, 2);
  EXPECT_TRUE(ros_conv::FromDepthImage(img, Info(3, 2), &pixels, &frame).ok());
  EXPECT_FALSE(ros_conv::FromDepthImage(img, Info(4, 2), &pixels, &frame).ok());  // size mismatch
  sensor_msgs::Image rgb = img;
  rgb.encoding = sensor_msgs::image_encodings::RGB8;
  const Status s = ros_conv::FromDepthImage(rgb, Info(3, 2), &pixels, &frame);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("encoding"), std::string::npos);
  sensor_msgs::Image cut = img;
  cut.data.resize(20);
  EXPECT_FALSE(ros_conv::FromDepthImage(cut, Info(3, 2), &pixels, &frame).ok());
  sensor_msgs::Image narrow = img;
  narrow.step = 8;
  EXPECT_FALSE(ros_conv::FromDepthImage(narrow, Info(3, 2), &pixels, &frame).ok());
  sensor_msgs::CameraInfo no_k = Info(3, 2);
  no_k.K[0] = 0.0;
  EXPECT_FALSE(ros_conv::FromDepthImage(img, no_k, &pixels, &frame).ok());
}

TEST(OctomapMsg, RoundTrip) {
  OccupancyMap map{OccupancyConfig()};
  std::vector<VoxelIndex> free;
  for (int x = -20; x < 20; ++x) {
    for (int y = -5; y < 5; ++y) free.emplace_back(x, y, 3);
  }
  map.integrateVoxels({VoxelIndex(1, 1, 1), VoxelIndex(-7, 2, 9)}, free);
  asu_msgs::Octomap msg;
  ros_conv::ToOctomapMsg(map.tree(), &msg);
  EXPECT_TRUE(msg.binary);
  EXPECT_EQ(msg.id, "OcTree");
  EXPECT_DOUBLE_EQ(msg.resolution, 0.05);
  std::unique_ptr<octomap::OcTree> back;
  ASSERT_TRUE(ros_conv::FromOctomapMsg(msg, &back).ok());
  EXPECT_TRUE(test::SameOccupancy(map.tree(), *back));
  asu_msgs::Octomap again;
  ros_conv::ToOctomapMsg(*back, &again);
  EXPECT_EQ(again.data, msg.data);

  asu_msgs::Octomap wrong = msg;
  wrong.id = "ColorOcTree";
  EXPECT_FALSE(ros_conv::FromOctomapMsg(wrong, &back).ok());
  wrong = msg;
  wrong.data.pop_back();
  EXPECT_FALSE(ros_conv::FromOctomapMsg(wrong, &back).ok());
}

TEST(OccupancyInfoMsg, RoundTrip) {
  OccupancyMap map{OccupancyConfig()};
  std::vector<VoxelIndex> free;
  for (int x = -6; x < 6; ++x) {
    for (int y = -3; y < 3; ++y) free.emplace_back(x, y, 5);
  }
  map.integrateVoxels({VoxelIndex(1, 1, 5), VoxelIndex(-7, 2, 9)}, free);
  asu_msgs::OccupancyInfo msg;
  ros_conv::ToOccupancyInfoMsg(map.infoLayer(), map.config(), &msg);
  EXPECT_DOUBLE_EQ(msg.voxel_size_m, 0.05);
  EXPECT_EQ(msg.cell_voxels, 4);
  EXPECT_NEAR(msg.unknown_voxel_gain_nats, 0.0512092, 1e-6);
  // Cells x -2..1, y -1..0 at z 1, and (-2, 0, 2) of the second hit; sorted by (x, y, z).
  ASSERT_EQ(msg.known.size(), 9u);
  ASSERT_EQ(msg.cells.size(), 27u);
  EXPECT_EQ(std::vector<int>(msg.cells.begin(), msg.cells.begin() + 9),
            (std::vector<int>{-2, -1, 1, -2, 0, 1, -2, 0, 2}));
  EXPECT_EQ(msg.known[2], 1);
  EXPECT_EQ(msg.occupied[2], 1);
  std::size_t known = 0;
  for (std::uint16_t k : msg.known) known += k;
  EXPECT_EQ(known, free.size() + 1);  // (1, 1, 5) is among the free voxels: hits win

  OccupancyInfoData data;
  ASSERT_TRUE(ros_conv::FromOccupancyInfoMsg(msg, &data).ok());
  EXPECT_EQ(data.cell_voxels, 4);
  EXPECT_DOUBLE_EQ(data.voxel_size_m, 0.05);
  EXPECT_EQ(data.unknown_voxel_gain_nats, msg.unknown_voxel_gain_nats);
  ASSERT_EQ(data.cells.size(), map.infoLayer().cells().size());
  for (const auto& [index, cell] : data.cells) {
    const CoarseInfoLayer::Cell* original = map.infoLayer().find(index);
    ASSERT_NE(original, nullptr);
    EXPECT_EQ(cell, *original);
  }
  EXPECT_EQ(data.cells, map.infoLayer().sortedCells());

  const auto rejects = [&](void (*change)(asu_msgs::OccupancyInfo*)) {
    asu_msgs::OccupancyInfo bad = msg;
    change(&bad);
    OccupancyInfoData out = data;
    const Status s = ros_conv::FromOccupancyInfoMsg(bad, &out);
    EXPECT_EQ(out.cells, data.cells);  // untouched
    return !s.ok();
  };
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->cells.pop_back(); }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->known.pop_back(); }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->frontier.push_back(0); }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->geometry_info_nats.pop_back(); }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->cell_voxels = 0; }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->voxel_size_m = NAN; }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->unknown_voxel_gain_nats = INFINITY; }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->geometry_info_nats[3] = NAN; }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->known[0] = 65; }));
  EXPECT_TRUE(rejects([](asu_msgs::OccupancyInfo* m) { m->occupied[1] = m->known[1]; }));
  EXPECT_FALSE(rejects([](asu_msgs::OccupancyInfo* m) { m->header.frame_id = "map"; }));
}

TEST(GridMsgs, OccupancyGridAndDistanceImageShareTheGeometry) {
  ObstacleGrid grid;
  grid.geometry.min_ix = -3;
  grid.geometry.min_iy = 2;
  grid.geometry.width = 3;
  grid.geometry.height = 2;
  grid.cells = {kCellUnknown, kCellFree, kCellOccupied, kCellFree, kCellFree, kCellFree};
  nav_msgs::OccupancyGrid msg;
  ros_conv::ToOccupancyGridMsg(grid, &msg);
  EXPECT_NEAR(msg.info.origin.position.x, -0.15, 1e-12);
  EXPECT_NEAR(msg.info.origin.position.y, 0.10, 1e-12);
  EXPECT_EQ(msg.info.width, 3u);
  EXPECT_FLOAT_EQ(msg.info.resolution, 0.05f);
  EXPECT_EQ(msg.data[2], 100);
  EXPECT_EQ(msg.data[0], -1);
  const ObstacleGrid back = ros_conv::FromOccupancyGridMsg(msg);
  EXPECT_EQ(back.cells, grid.cells);
  EXPECT_EQ(back.geometry.min_ix, -3);
  EXPECT_EQ(back.geometry.min_iy, 2);

  const DistanceField field = DistanceFieldOf(grid);
  sensor_msgs::Image img;
  ros_conv::ToDistanceImageMsg(field, &img);
  EXPECT_EQ(img.encoding, "32FC1");
  EXPECT_EQ(img.width, 3u);
  EXPECT_EQ(img.height, 2u);
  float d[6];
  std::memcpy(d, img.data.data(), sizeof(d));
  EXPECT_FLOAT_EQ(d[2], 0.0f);                       // the obstacle, cell (2, 0)
  EXPECT_FLOAT_EQ(d[0], 0.10f);                      // two cells left of it
  EXPECT_NEAR(d[3], 0.05f * std::sqrt(5.0f), 1e-6);  // cell (0, 1)
}

TEST(VoxelCloud, HoldsVoxelCentres) {
  sensor_msgs::PointCloud2 cloud;
  ros_conv::ToVoxelCloudMsg({VoxelIndex(0, 0, 0), VoxelIndex(-2, 3, 10)}, 0.05, &cloud);
  EXPECT_EQ(cloud.width, 2u);
  EXPECT_EQ(cloud.height, 1u);
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
  EXPECT_FLOAT_EQ(*x, 0.025f);
  ++x;
  ++y;
  ++z;
  EXPECT_FLOAT_EQ(*x, -0.075f);
  EXPECT_FLOAT_EQ(*y, 0.175f);
  EXPECT_FLOAT_EQ(*z, 0.525f);
}

TEST(TransformMsg, ToIsometry) {
  geometry_msgs::Transform t;
  t.translation.x = 1.0;
  t.rotation.z = std::sin(0.25);
  t.rotation.w = std::cos(0.25);
  const Isometry3d T = ros_common::IsometryFromTransformMsg(t);
  EXPECT_NEAR(YawOf(T), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(T.translation().x(), 1.0);
}

}  // namespace
}  // namespace asu::occupancy
