// The player's ROS face (rostest player_node.test): a small TUM recording written by the test,
// played in-process at 4x; what a consumer sees on the topics.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <filesystem>
#include <mutex>

#include "../synthetic_views.h"
#include "asu_recordings/ros/rgbd_player.h"
#include "asu_recordings/sequence_writer.h"
#include "asu_ros_common/ros/conversions.h"

namespace asu::recordings {
namespace {

struct Seen {
  std::mutex m;
  std::vector<std::string> events;  // "tf STAMP", "depth STAMP", ...
  std::vector<double> clock_s;
  std::vector<geometry_msgs::TransformStamped> tf;
  std::vector<sensor_msgs::Image> depth;
  std::vector<sensor_msgs::CameraInfo> info;
  std::string status;
};

std::string Stamp(const ros::Time& t) { return std::to_string(t.toNSec()); }

TEST(PlayerNode, PublishesEveryFrameWithItsPoseFirstAndSkipsABrokenOne) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("asu_player_node_" + std::to_string(::getpid())))
          .string();
  std::filesystem::remove_all(dir);
  const PinholeCamera camera = testing::SmallCamera();
  std::vector<RgbdFrame> frames;
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(RecordingFormat::kTum, dir).ok());
  for (int i = 0; i < 6; ++i) {
    const Isometry3d T = testing::LookAlong(Vector3d(0.1 * i, 0, 1.2), Vector3d(1, 0.1 * i, -0.5),
                                            Vector3d::UnitZ());
    frames.push_back(testing::RenderFrame({testing::PlanePatch()}, camera, T, 50.0 + i / 30.0));
    ASSERT_TRUE(writer.add(frames.back()).ok());
  }
  ASSERT_TRUE(writer.close().ok());
  char broken[64];
  std::snprintf(broken, sizeof(broken), "/depth/%.6f.png", frames[3].stamp_s);
  std::filesystem::remove(dir + broken);

  ros::NodeHandle nh;
  Seen seen;
  auto note = [&seen](const std::string& e) {
    std::lock_guard<std::mutex> lock(seen.m);
    seen.events.push_back(e);
  };
  ros::Subscriber clock_sub = nh.subscribe<rosgraph_msgs::Clock>(
      "/clock", 1000, [&](const rosgraph_msgs::ClockConstPtr& m) {
        std::lock_guard<std::mutex> lock(seen.m);
        seen.clock_s.push_back(m->clock.toSec());
      });
  ros::Subscriber tf_sub =
      nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&](const tf2_msgs::TFMessageConstPtr& m) {
        note("tf " + Stamp(m->transforms.at(0).header.stamp));
        std::lock_guard<std::mutex> lock(seen.m);
        seen.tf.push_back(m->transforms.at(0));
      });
  ros::Subscriber depth_sub = nh.subscribe<sensor_msgs::Image>(
      "camera/depth/image_raw", 100, [&](const sensor_msgs::ImageConstPtr& m) {
        note("depth " + Stamp(m->header.stamp));
        std::lock_guard<std::mutex> lock(seen.m);
        seen.depth.push_back(*m);
      });
  ros::Subscriber info_sub = nh.subscribe<sensor_msgs::CameraInfo>(
      "camera/rgb/camera_info", 100, [&](const sensor_msgs::CameraInfoConstPtr& m) {
        std::lock_guard<std::mutex> lock(seen.m);
        seen.info.push_back(*m);
      });
  ros::Subscriber status_sub =
      nh.subscribe<std_msgs::String>("player/status", 10, [&](const std_msgs::StringConstPtr& m) {
        std::lock_guard<std::mutex> lock(seen.m);
        seen.status = m->data;
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();

  PlayerConfig config;
  config.directory = dir;
  config.fx_px = camera.fx_px;
  config.fy_px = camera.fy_px;
  config.cx_px = camera.cx_px;
  config.cy_px = camera.cy_px;
  config.rate = 4.0;
  config.min_subscribers = 1;
  config.wait_for_subscribers_s = 10.0;
  config.hold_clock_at_end = false;
  config.floor.pixel_stride = 2;
  config.floor.num_frames = 3;
  config.floor.frame_stride = 1;
  PreparedRecording rec;
  ASSERT_TRUE(PrepareRecording(config, &rec).ok());
  ASSERT_TRUE(rec.floor.found) << rec.floor.message;
  const Isometry3d T_map_world = rec.T_map_world;
  // The tf and clock subscriptions must be connected too before playing.
  for (int i = 0; i < 100 && (clock_sub.getNumPublishers() == 0 || tf_sub.getNumPublishers() == 0);
       ++i) {
    ros::WallDuration(0.05).sleep();
  }
  RgbdPlayer player(nh, config, std::move(rec));
  for (int i = 0; i < 100 && (clock_sub.getNumPublishers() == 0 || tf_sub.getNumPublishers() == 0);
       ++i) {
    ros::WallDuration(0.05).sleep();
  }
  const PlaybackCounts counts = player.run();
  ros::WallDuration(0.5).sleep();
  std::filesystem::remove_all(dir);

  EXPECT_EQ(counts.published, 5u);
  EXPECT_EQ(counts.unreadable, 1u);
  EXPECT_NE(counts.last_error.find(broken), std::string::npos) << counts.last_error;
  std::lock_guard<std::mutex> lock(seen.m);
  EXPECT_EQ(seen.status.rfind("finished: 5 of 6 frames published", 0), 0u) << seen.status;
  ASSERT_EQ(seen.depth.size(), 5u);
  ASSERT_EQ(seen.tf.size(), 5u);
  ASSERT_EQ(seen.info.size(), 5u);
  EXPECT_EQ(seen.depth[0].encoding, "32FC1");
  EXPECT_EQ(seen.depth[0].header.frame_id, "camera_optical_frame");
  EXPECT_DOUBLE_EQ(seen.info[0].K[0], camera.fx_px);
  // Every image comes after the pose at its stamp; /clock never runs backwards and reaches it.
  for (const sensor_msgs::Image& d : seen.depth) {
    const auto img =
        std::find(seen.events.begin(), seen.events.end(), "depth " + Stamp(d.header.stamp));
    const auto pose =
        std::find(seen.events.begin(), seen.events.end(), "tf " + Stamp(d.header.stamp));
    ASSERT_NE(pose, seen.events.end());
    EXPECT_LT(pose - seen.events.begin(), img - seen.events.begin());
  }
  ASSERT_FALSE(seen.clock_s.empty());
  EXPECT_TRUE(std::is_sorted(seen.clock_s.begin(), seen.clock_s.end()));
  EXPECT_GE(seen.clock_s.back(), seen.depth.back().header.stamp.toSec());
  EXPECT_LT(seen.clock_s.front(), frames[0].stamp_s);
  // The poses: the recording's, in the map the floor fit chose (the floor at z = 0, so the
  // camera 1.2 m up); frame 3 (broken) is missing.
  const int kept[5] = {0, 1, 2, 4, 5};
  for (int k = 0; k < 5; ++k) {
    const Isometry3d T = ros_common::IsometryFromTransformMsg(seen.tf[k].transform);
    EXPECT_TRUE(T.isApprox(T_map_world * frames[kept[k]].T_world_camera, 1e-6)) << k;
    EXPECT_NEAR(T.translation().z(), 1.2, 0.01);
    EXPECT_NEAR(seen.depth[k].header.stamp.toSec(), frames[kept[k]].stamp_s, 1e-6);
  }
}

}  // namespace
}  // namespace asu::recordings

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "player_node_test");
  return RUN_ALL_TESTS();
}
