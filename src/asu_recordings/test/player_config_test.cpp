#include "asu_recordings/player_config.h"

#include <gtest/gtest.h>

#include "asu_recordings/sequence_writer.h"
#include "synthetic_views.h"
#include "test_dir.h"

namespace asu::recordings {
namespace {

// A 640 x 480 TUM sequence: the camera 1.3 m above a floor 0.5 m below the world origin, whose
// up is the world's +y (so the map must be rotated and shifted).
void WriteFloorSequence(const std::string& dir, int n, RecordingFormat format = RecordingFormat::kTum) {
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
  ASSERT_TRUE(writer.add(testing::RenderFrame({testing::PlanePatch()}, testing::SmallCamera(),
                                              testing::LookAlong(Vector3d(0, 0, 1), Vector3d(1, 0, -1),
                                                                 Vector3d::UnitZ()), 1.0)).ok());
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
  ASSERT_TRUE(PrepareRecording(config, &rec).ok()) ;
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
