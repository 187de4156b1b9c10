#include "asu_recordings/ros/bag_export.h"

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <filesystem>
#include <map>

#include "../synthetic_views.h"
#include "../test_dir.h"
#include "asu_recordings/sequence_writer.h"

namespace asu::recordings {
namespace {

TEST(BagExport, EveryReadableFrameWithItsPoseAndNoHalfBag) {
  testing::TempDir dir;
  const PinholeCamera camera = testing::SmallCamera();
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(RecordingFormat::kRedwood, dir / "seq").ok());
  for (int i = 0; i < 4; ++i) {
    const Isometry3d T =
        testing::LookAlong(Vector3d(0.1 * i, 0, 1.0), Vector3d(1, 0, -0.6), Vector3d::UnitZ());
    ASSERT_TRUE(writer.add(testing::RenderFrame({testing::PlanePatch()}, camera, T, 0.0)).ok());
  }
  ASSERT_TRUE(writer.close().ok());
  // Frame 2's colour image cut short: it cannot be read (a deleted one would unpair the folders).
  std::filesystem::resize_file(dir / "seq/color/000002.png", 100);
  PlayerConfig config;
  config.directory = dir / "seq";
  config.fx_px = config.fy_px = camera.fx_px;
  config.cx_px = camera.cx_px;
  config.cy_px = camera.cy_px;
  config.depth_encoding = "16UC1";
  config.floor.pixel_stride = 2;
  PreparedRecording rec;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  PlaybackCounts counts;
  ASSERT_TRUE(WriteRecordingBag(config, rec, dir / "out.bag", &counts).ok());
  EXPECT_EQ(counts.published, 3u);
  EXPECT_EQ(counts.unreadable, 1u);
  EXPECT_NE(counts.last_error.find("000002.png"), std::string::npos) << counts.last_error;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bag.tmp"));

  rosbag::Bag bag(dir / "out.bag", rosbag::bagmode::Read);
  std::map<std::string, int> per_topic;
  std::vector<double> depth_stamps;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    ++per_topic[m.getTopic()];
    if (auto img = m.instantiate<sensor_msgs::Image>();
        img && m.getTopic() == "/camera/depth/image_raw") {
      EXPECT_EQ(img->encoding, "16UC1");
      EXPECT_EQ(m.getTime(), img->header.stamp);
      depth_stamps.push_back(img->header.stamp.toSec());
    }
    if (auto tf = m.instantiate<tf2_msgs::TFMessage>()) {
      ASSERT_EQ(tf->transforms.size(), 1u);
      EXPECT_NEAR(tf->transforms[0].transform.translation.z, 1.0, 0.01);  // floor at z = 0
    }
  }
  for (const char* t : {"/tf", "/camera/depth/image_raw", "/camera/rgb/image_raw",
                        "/camera/depth/camera_info", "/camera/rgb/camera_info"}) {
    EXPECT_EQ(per_topic[t], 3) << t;
  }
  ASSERT_EQ(depth_stamps.size(), 3u);
  // Frames 0, 1 and 3 at 2 s + i / 30 Hz.
  EXPECT_NEAR(depth_stamps[2], 2.0 + 3.0 / 30.0, 1e-6);
}

TEST(BagExport, NoFrameNoBag) {
  testing::TempDir dir;
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(RecordingFormat::kSevenScenes, dir / "seq").ok());
  const PinholeCamera camera = testing::SmallCamera();
  ASSERT_TRUE(
      writer
          .add(testing::RenderFrame(
              {testing::PlanePatch()}, camera,
              testing::LookAlong(Vector3d(0, 0, 1), Vector3d(1, 0, -1), Vector3d::UnitZ()), 0.0))
          .ok());
  ASSERT_TRUE(writer.close().ok());
  PlayerConfig config;
  config.directory = dir / "seq";
  config.fx_px = config.fy_px = camera.fx_px;
  config.cx_px = camera.cx_px;
  config.cy_px = camera.cy_px;
  PreparedRecording rec;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  std::filesystem::remove(dir / "seq/frame-000000.pose.txt");
  PlaybackCounts counts;
  const Status s = WriteRecordingBag(config, rec, dir / "out.bag", &counts);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("frame-000000.pose.txt"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bag"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bag.tmp"));
}

}  // namespace
}  // namespace asu::recordings
