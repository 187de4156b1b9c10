// Recordings written from the simulator's renderer in every layout, read back by the readers and
// prepared by the player: poses as written, plausible depths, and the floor found where the
// simulator's floor is (z = 0 of its map) although the recording's world is tilted and shifted.
#include <gtest/gtest.h>

#include <cmath>

#include "../tools/sim_sequence.h"
#include "asu_recordings/player_config.h"
#include "test_dir.h"

namespace asu::recordings {
namespace {

class SimSequence_ : public ::testing::TestWithParam<RecordingFormat> {};

TEST_P(SimSequence_, ReadBackAndFloorFound) {
  testing::TempDir dir;
  SimSequenceConfig config;
  config.format = GetParam();
  config.directory = dir.str();
  config.frames = 12;
  config.floor_area_m2 = 30.0;
  config.write_ground_truth = false;
  SimSequence written;
  ASSERT_TRUE(WriteSimSequence(config, &written).ok());
  ASSERT_EQ(written.T_world_camera.size(), 12u);

  PlayerConfig player;
  player.directory = dir.str();
  player.floor.num_frames = 4;
  PreparedRecording rec;
  const Status s = PrepareRecording(player, &rec);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(rec.reader->format(), GetParam());
  // The simulator's Kinect from the camera_intrinsic.json written next to the images (7-Scenes'
  // own default would be 585 px).
  EXPECT_DOUBLE_EQ(rec.camera.fx_px, 525.0);
  EXPECT_NE(rec.camera_source.find("camera_intrinsic.json"), std::string::npos);
  ASSERT_EQ(rec.reader->size(), 12u);
  for (std::size_t i = 0; i < rec.reader->size(); i += 5) {
    RgbdFrame f;
    ASSERT_TRUE(rec.reader->read(i, &f).ok());
    ASSERT_TRUE(f.has_pose);
    EXPECT_LT(
        (f.T_world_camera.matrix() - written.T_world_camera[i].matrix()).cwiseAbs().maxCoeff(),
        1e-5);
    int valid = 0;
    for (auto it = f.depth_m.begin<float>(); it != f.depth_m.end<float>(); ++it) {
      if (!std::isnan(*it)) {
        ++valid;
        ASSERT_GE(*it, 0.4f);
        ASSERT_LE(*it, 4.6f);
      }
    }
    EXPECT_GT(valid, 640 * 480 / 3);
  }
  ASSERT_TRUE(rec.floor.found) << rec.floor.message;
  // map <- sim map: the floor (z = 0 there) at z = 0, up along up, within 1 deg and 1.5 cm
  // (kinect noise: 1 cm at 2 m).
  const Isometry3d T = rec.T_map_world * config.T_world_map;
  EXPECT_LT(std::acos(std::min(1.0, T.linear()(2, 2))) * 180.0 / M_PI, 1.0);
  for (const Vector3d& p : {Vector3d(0, 0, 0), Vector3d(3, 1, 0), Vector3d(-2, 2, 0)}) {
    EXPECT_NEAR((T * p).z(), 0.0, 0.015) << p.transpose();
  }
}

// The simulator's houses have their walls along its map's axes, and the recording's world is
// turned by 46 deg (and tilted) against that map: the prepared map frame, which the player
// publishes, has the floor at z = 0 and the walls along x and y again, for a level and a
// pitched camera.
class SimWalls : public ::testing::TestWithParam<double> {};

TEST_P(SimWalls, PreparedMapIsWallAligned) {
  testing::TempDir dir;
  SimSequenceConfig config;
  config.directory = dir.str();
  config.frames = 60;
  config.floor_area_m2 = 30.0;
  config.pitch_down_rad = GetParam() * M_PI / 180.0;
  config.write_ground_truth = false;
  SimSequence written;
  ASSERT_TRUE(WriteSimSequence(config, &written).ok());
  PlayerConfig player;
  player.directory = dir.str();
  player.floor.num_frames = 12;
  player.floor.frame_stride = 5;
  PreparedRecording rec;
  const Status s = PrepareRecording(player, &rec);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(rec.floor.found) << rec.floor.message;
  ASSERT_TRUE(rec.walls.found) << rec.walls.message;
  EXPECT_GT(rec.walls.support, 0.5) << rec.walls.message;
  const Isometry3d T = rec.T_map_world * config.T_world_map;  // map <- simulator's map
  EXPECT_LT(std::acos(std::min(1.0, T.linear()(2, 2))) * 180.0 / M_PI, 1.0);
  EXPECT_NEAR((T * Vector3d(1, 1, 0)).z(), 0.0, 0.015);
  const double yaw_deg = YawOf(T) * 180.0 / M_PI;
  EXPECT_NEAR(std::remainder(yaw_deg, 90.0), 0.0, 1.0) << rec.walls.message;
  // Without the alignment the map keeps the world's heading, ~45 deg off the walls.
  player.align_walls = false;
  PreparedRecording plain;
  ASSERT_TRUE(PrepareRecording(player, &plain).ok());
  EXPECT_TRUE(plain.walls.message.empty());
  EXPECT_GT(
      std::abs(std::remainder(YawOf(plain.T_map_world * config.T_world_map) * 180.0 / M_PI, 90.0)),
      30.0);
}

INSTANTIATE_TEST_SUITE_P(Pitch, SimWalls, ::testing::Values(0.0, 20.0));

INSTANTIATE_TEST_SUITE_P(Layouts, SimSequence_,
                         ::testing::Values(RecordingFormat::kTum, RecordingFormat::kRedwood,
                                           RecordingFormat::kSevenScenes));

}  // namespace
}  // namespace asu::recordings
