#include "asu_recordings/player_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "asu_recordings/sequence_writer.h"
#include "synthetic_views.h"
#include "test_dir.h"

namespace asu::recordings {
namespace {

// A 640 x 480 TUM sequence: the camera 1.3 m above a floor 0.5 m below the world origin, whose
// up is the world's +y (so the map must be rotated and shifted).
void WriteFloorSequence(const std::string& dir, int n,
                        RecordingFormat format = RecordingFormat::kTum) {
  PinholeCamera camera;  // Kinect
  testing::PlanePatch floor;
  floor.n = Vector3d::UnitY();
  floor.d = 0.5;  // y = -0.5
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(format, dir).ok());
  for (int i = 0; i < n; ++i) {
    const Isometry3d T = testing::LookAlong(Vector3d(0.2 * i, 0.8, 0.0),
                                            Vector3d(1.0, -0.6, 0.2 * i), Vector3d::UnitY());
    ASSERT_TRUE(writer.add(testing::RenderFrame({floor}, camera, T, 5.0 + i / 30.0)).ok());
  }
  ASSERT_TRUE(writer.close().ok());
}

TEST(PrepareRecording, FitsTheFloorAndAutoDetects) {
  testing::TempDir dir;
  WriteFloorSequence(dir.str(), 3);
  PlayerConfig config;
  config.directory = dir.str();
  config.floor.num_frames = 3;
  config.floor.frame_stride = 1;
  PreparedRecording rec;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  EXPECT_EQ(rec.reader->format(), RecordingFormat::kTum);
  EXPECT_EQ(rec.end, 3u);
  EXPECT_EQ(rec.camera.width_px, 640);
  ASSERT_TRUE(rec.floor.found) << rec.floor.message;
  EXPECT_EQ(rec.map_source, "floor fit");
  EXPECT_NEAR((rec.T_map_world * Vector3d(3.0, -0.5, 2.0)).z(), 0.0, 1e-3);
  EXPECT_NEAR((rec.T_map_world * Vector3d(0.0, 0.8, 0.0)).z(), 1.3, 1e-3);
  const std::string json = PreparedRecordingJson(rec);
  EXPECT_NE(json.find("\"format\": \"tum\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"floor_found\": true"), std::string::npos) << json;
  // A floor and no walls: the heading is kept, and the JSON says so.
  EXPECT_FALSE(rec.walls.found);
  EXPECT_NE(json.find("\"walls_aligned\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"wall_message\": \"walls not aligned"), std::string::npos) << json;
  EXPECT_NE(json.find("\"T_map_world\": ["), std::string::npos) << json;
  EXPECT_NE(json.find("\"fx_px\": 525"), std::string::npos) << json;
}

TEST(PrepareRecording, TransformParameterWinsOverTheFit) {
  testing::TempDir dir;
  WriteFloorSequence(dir.str(), 2, RecordingFormat::kRedwood);
  PlayerConfig config;
  config.directory = dir.str();
  config.format = "redwood";
  config.T_map_world = {0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0};
  config.max_frames = 1;
  PreparedRecording rec;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  EXPECT_EQ(rec.end, 1u);
  EXPECT_TRUE(rec.floor.message.empty());
  EXPECT_NEAR(rec.T_map_world.translation().z(), 2.0, 1e-12);
}

TEST(PrepareRecording, RequireFloorFailsWithoutOne) {
  testing::TempDir dir;
  WriteFloorSequence(dir.str(), 2);
  PlayerConfig config;
  config.directory = dir.str();
  config.require_floor = true;
  config.floor.max_tilt_deg = 1.0;  // the cameras look 30 deg down: no plane passes the prior
  PreparedRecording rec;
  const Status s = PrepareRecording(config, &rec);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no floor"), std::string::npos) << s.message();
  config.require_floor = false;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  EXPECT_FALSE(rec.floor.found);
  EXPECT_NE(rec.map_source.find("fallback"), std::string::npos);
}

TEST(PrepareRecording, ImageSizeMustMatchThePreset) {
  testing::TempDir dir;
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(RecordingFormat::kSevenScenes, dir.str()).ok());
  ASSERT_TRUE(
      writer
          .add(testing::RenderFrame(
              {testing::PlanePatch()}, testing::SmallCamera(),
              testing::LookAlong(Vector3d(0, 0, 1), Vector3d(1, 0, -1), Vector3d::UnitZ()), 1.0))
          .ok());
  ASSERT_TRUE(writer.close().ok());
  PlayerConfig config;
  config.directory = dir.str();
  PreparedRecording rec;
  Status s = PrepareRecording(config, &rec);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("160x120"), std::string::npos) << s.message();
  config.fx_px = config.fy_px = 131.25;
  config.cx_px = 79.5;
  config.cy_px = 59.5;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  EXPECT_EQ(rec.camera.width_px, 160);
  EXPECT_DOUBLE_EQ(rec.camera.fx_px, 131.25);
}

TEST(PlayerConfig, ValidateNamesTheParameter) {
  PlayerConfig c;
  EXPECT_NE(c.validate().message().find("~dir"), std::string::npos);
  c.directory = "/tmp";
  EXPECT_TRUE(c.validate().ok());
  c.format = "kitti";
  EXPECT_NE(c.validate().message().find("~format"), std::string::npos);
  c.format = "auto";
  c.depth_encoding = "mono8";
  EXPECT_NE(c.validate().message().find("~depth_encoding"), std::string::npos);
  c.depth_encoding = "16UC1";
  c.T_map_world = {1, 2, 3};
  EXPECT_NE(c.validate().message().find("~T_map_world"), std::string::npos);
  c.T_map_world.clear();
  c.camera = "zed";
  EXPECT_NE(c.validate().message().find("~camera"), std::string::npos);
  c.camera = "tum_fr2";
  c.rate = 0.0;
  EXPECT_NE(c.validate().message().find("~rate"), std::string::npos);
}

TEST(CameraPreset, LayoutDefaults) {
  PinholeCamera c;
  ASSERT_TRUE(CameraPreset("default", RecordingFormat::kSevenScenes, &c));
  EXPECT_DOUBLE_EQ(c.fx_px, 585.0);
  ASSERT_TRUE(CameraPreset("default", RecordingFormat::kTum, &c));
  EXPECT_DOUBLE_EQ(c.fx_px, 525.0);
  ASSERT_TRUE(CameraPreset("tum_fr1", RecordingFormat::kTum, &c));
  EXPECT_DOUBLE_EQ(c.cy_px, 255.3);
  EXPECT_FALSE(CameraPreset("nope", RecordingFormat::kTum, &c));
}

}  // namespace
}  // namespace asu::recordings

namespace asu::recordings {
namespace {

// The real TUM frame as a one-frame TUM recording (the camera at the world origin): the floor of
// the office is found below the desk, the camera a plausible hand-held height above it.
TEST(RealTumFrame, FloorFoundUnderTheDesk) {
  const std::string samples = ASU_RGBD_SAMPLES_DIR;
  if (!std::filesystem::exists(samples + "/TUM_depth.png")) {
    GTEST_SKIP() << "no " << samples << "/TUM_depth.png (../shared/data/rgbd_samples absent)";
  }
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "rgb");
  std::filesystem::create_directories(dir / "depth");
  std::filesystem::copy_file(samples + "/TUM_color.png", dir / "rgb/1.000000.png");
  std::filesystem::copy_file(samples + "/TUM_depth.png", dir / "depth/1.000000.png");
  testing::WriteText(dir / "rgb.txt", "1.000000 rgb/1.000000.png\n");
  testing::WriteText(dir / "depth.txt", "1.000000 depth/1.000000.png\n");
  testing::WriteText(dir / "groundtruth.txt", "1.0 0 0 0 0 0 0 1\n");
  PlayerConfig config;
  config.directory = dir.str();
  PreparedRecording rec;
  const Status s = PrepareRecording(config, &rec);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(rec.floor.found) << rec.floor.message;
  const double camera_height_m = rec.T_map_world.translation().z();
  EXPECT_GT(camera_height_m, 0.8) << rec.floor.message;
  EXPECT_LT(camera_height_m, 2.0) << rec.floor.message;
  // The real depth is noisy at 2-3 m: a few centimetres of spread around the plane.
  EXPECT_LT(rec.floor.rms_m, 0.015);
  RgbdFrame f;
  ASSERT_TRUE(rec.reader->read(0, &f).ok());
  // The desk top (image centre-left, rows around 230) sits at a desk's height above the floor.
  std::vector<double> heights;
  for (int v = 225; v < 240; ++v) {
    for (int u = 60; u < 300; u += 4) {
      const float z = f.depth_m.at<float>(v, u);
      if (!std::isnan(z))
        heights.push_back((rec.T_map_world * rec.camera.backProject(u, v, z)).z());
    }
  }
  ASSERT_GT(heights.size(), 100u);
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  EXPECT_NEAR(heights[heights.size() / 2], 0.73, 0.08);
}

}  // namespace
}  // namespace asu::recordings
