// rosrun asu_recordings asu_rgbd_player _dir:=DIR [_format:=auto] [_rate:=1.0] ...: plays a
// recorded RGB-D sequence on the camera topics in simulated time (see README.md).
// rosrun asu_recordings asu_rgbd_player DIR --bag OUT.bag [options]: writes a rosbag instead
// (no ROS master needed).
#include <ros/ros.h>

#include <opencv2/core/utils/logger.hpp>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "asu_recordings/ros/bag_export.h"
#include "asu_recordings/ros/player_params.h"
#include "asu_recordings/ros/rgbd_player.h"

namespace {

constexpr char kUsage[] =
    "usage: rosrun asu_recordings asu_rgbd_player _dir:=DIR [_format:=auto|tum|redwood|7scenes]\n"
    "         [_rate:=1.0] [_depth_encoding:=32FC1|16UC1] [_camera:=default] "
    "[_T_map_world:=[...]]\n"
    "         ... (publishes the recording on the camera topics in simulated time on /clock)\n"
    "       asu_rgbd_player DIR --bag OUT.bag [--format F] [--depth-encoding E] [--camera NAME]\n"
    "         [--fx F --fy F --cx C --cy C] [--start-frame N] [--max-frames N] [--no-floor-fit]\n"
    "         [--require-floor] [--no-wall-alignment] [--T-map-world 'x y z qx qy qz qw']\n"
    "         [--frame-rate HZ] [--depth-units-per-m U] [--info FILE]\n"
    "         (writes a rosbag; no ROS master needed)\n"
    "Layouts, parameters, the floor fit and the wall alignment: src/asu_recordings/README.md\n";

void LogPrepared(const asu::recordings::PreparedRecording& rec, std::ostream& out) {
  const asu::PinholeCamera& c = rec.camera;
  out << "asu_rgbd_player: " << rec.reader->describe() << "; playing frames [" << rec.first << ", "
      << rec.end << "); intrinsics " << c.width_px << "x" << c.height_px << " fx " << c.fx_px
      << " fy " << c.fy_px << " cx " << c.cx_px << " cy " << c.cy_px << " (" << rec.camera_source
      << "); map frame: " << rec.map_source;
  if (!rec.floor.message.empty()) out << " (" << rec.floor.message << ")";
  if (!rec.walls.message.empty()) out << "; " << rec.walls.message;
  const Eigen::Quaterniond q(rec.T_map_world.linear());
  const asu::Vector3d t = rec.T_map_world.translation();
  out << "; T_map_world = [" << t.x() << ", " << t.y() << ", " << t.z() << ", " << q.x() << ", "
      << q.y() << ", " << q.z() << ", " << q.w() << "]\n";
}

// ~info_path / --info FILE: what was prepared, as JSON (scripts/map_recording.sh reads it).
bool WriteInfo(const std::string& path, const asu::recordings::PreparedRecording& rec) {
  if (path.empty()) return true;
  std::ofstream out(path);
  out << asu::recordings::PreparedRecordingJson(rec);
  return static_cast<bool>(out);
}

int RunBag(const std::vector<std::string>& args) {
  asu::recordings::PlayerConfig config;
  std::string bag;
  asu::recordings::PreparedRecording rec;
  asu::Status s = asu::recordings::ParsePlayerArgs(args, &config, &bag);
  if (s.ok()) s = asu::recordings::PrepareRecording(config, &rec);
  if (!s.ok()) {
    std::cerr << "asu_rgbd_player: " << s.message() << "\n";
    return 1;
  }
  LogPrepared(rec, std::cerr);
  if (!WriteInfo(config.info_path, rec)) {
    std::cerr << "asu_rgbd_player: cannot write " << config.info_path << "\n";
    return 1;
  }
  if (rec.floor.message.size() > 0 && !rec.floor.found) {
    std::cerr << "asu_rgbd_player: WARNING: " << rec.floor.message << "\n";
  }
  if (!rec.walls.message.empty() && !rec.walls.found) {
    std::cerr << "asu_rgbd_player: WARNING: " << rec.walls.message << "\n";
  }
  asu::recordings::PlaybackCounts counts;
  s = asu::recordings::WriteRecordingBag(config, rec, bag, &counts);
  if (!s.ok()) {
    std::cerr << "asu_rgbd_player: " << s.message() << "\n";
    return 1;
  }
  std::cerr << "asu_rgbd_player: wrote " << bag << ": " << counts.summary() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A damaged image is reported once, by the player, with its name; not by OpenCV as well.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args) {
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    }
  }
  for (const std::string& a : args) {
    if (a == "--bag") return RunBag(args);
  }
  ros::init(argc, argv, "asu_rgbd_player");
  ros::NodeHandle nh, nh_private("~");
  asu::recordings::PlayerConfig config;
  asu::recordings::PreparedRecording rec;
  asu::Status s = asu::recordings::LoadPlayerParams(nh_private, &config);
  if (s.ok()) s = asu::recordings::PrepareRecording(config, &rec);
  if (!s.ok()) {
    ROS_FATAL("asu_rgbd_player: %s", s.message().c_str());
    return 1;
  }
  std::ostringstream line;
  LogPrepared(rec, line);
  ROS_INFO("%s", line.str().c_str());
  if (!WriteInfo(config.info_path, rec)) {
    ROS_FATAL("asu_rgbd_player: cannot write ~info_path %s", config.info_path.c_str());
    return 1;
  }
  if (!rec.floor.message.empty() && !rec.floor.found) {
    ROS_WARN("asu_rgbd_player: %s; the map is %s. Give ~T_map_world to set it yourself.",
             rec.floor.message.c_str(), rec.map_source.c_str());
  }
  if (!rec.walls.message.empty() && !rec.walls.found) {
    ROS_WARN("asu_rgbd_player: %s. Give ~T_map_world to set the map yourself.",
             rec.walls.message.c_str());
  }
  asu::recordings::RgbdPlayer player(nh, config, std::move(rec));
  const asu::recordings::PlaybackCounts counts = player.run();
  return counts.published > 0 ? 0 : 1;
}
