#include "bridge_test_support.h"

#include <asu_msgs/CollisionEvent.h>
#include <asu_msgs/ExplorationScore.h>
#include <asu_msgs/FusionStatus.h>
#include <asu_msgs/OccupancyStatus.h>
#include <asu_msgs/PlannerStatus.h>
#include <asu_msgs/SemanticObjects.h>
#include <asu_msgs/SemanticStatus.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/master.h>
#include <ros/network.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>

namespace asu::telemetry::rostest {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

geometry_msgs::Quaternion Yaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

diagnostic_msgs::KeyValue Kv(const std::string& k, const std::string& v) {
  diagnostic_msgs::KeyValue kv;
  kv.key = k;
  kv.value = v;
  return kv;
}

// True when some process has path open (reads /proc/<pid>/fd; processes we may not inspect are
// skipped, which is fine for the test's own children).
bool FileOpenByAnyProcess(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(path, ec);
  for (fs::directory_iterator proc("/proc", ec), end; !ec && proc != end; proc.increment(ec)) {
    const std::string pid = proc->path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code fd_ec;
    for (fs::directory_iterator fd(proc->path() / "fd", fd_ec), fd_end; !fd_ec && fd != fd_end;
         fd.increment(fd_ec)) {
      std::error_code link_ec;
      const fs::path held = fs::read_symlink(fd->path(), link_ec);
      if (!link_ec && held == target) return true;
    }
  }
  return false;
}

bool LookupNode(const std::string& name, std::string* uri) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return false;
  *uri = static_cast<std::string>(payload);
  return true;
}

}  // namespace

bool WaitUntil(const std::function<bool()>& done, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (done()) return true;
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

bool ShutdownNode(const std::string& name, double timeout_s) {
  std::string uri, host;
  uint32_t port = 0;
  if (!LookupNode(name, &uri) || !ros::network::splitURI(uri, host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue args, result;
  args[0] = ros::this_node::getName();
  args[1] = "test done";
  client.execute("shutdown", args, result);
  return WaitUntil([&] { return !LookupNode(name, &uri); }, timeout_s);
}

bool WaitUntilFileClosed(const std::string& path, double timeout_s) {
  return WaitUntil([&] { return !FileOpenByAnyProcess(path); }, timeout_s);
}

InputPublisher::InputPublisher(ros::NodeHandle nh) : nh_(nh) {
  odom_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  gt_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odom", 10);
  collision_ = nh_.advertise<asu_msgs::CollisionEvent>("collisions", 10);
  planner_ = nh_.advertise<asu_msgs::PlannerStatus>("planner/status", 200);
  nbv_ = nh_.advertise<geometry_msgs::PoseStamped>("planner/nbv", 10);
  path_ = nh_.advertise<nav_msgs::Path>("planner/path", 10);
  diagnostics_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  fusion_ = nh_.advertise<asu_msgs::FusionStatus>("fusion_status", 10);
  occupancy_ = nh_.advertise<asu_msgs::OccupancyStatus>("occupancy_status", 10);
  semantic_ = nh_.advertise<asu_msgs::SemanticStatus>("semantic/status", 10);
  objects_ = nh_.advertise<asu_msgs::SemanticObjects>("semantic/objects", 10);
  grid_ = nh_.advertise<nav_msgs::OccupancyGrid>("obstacle_map", 10);
  referee_ = nh_.advertise<asu_msgs::ExplorationScore>("referee/score", 10);
}

bool InputPublisher::connected(size_t n) const {
  for (const ros::Publisher* p :
       {&odom_, &gt_, &collision_, &planner_, &nbv_, &path_, &diagnostics_, &fusion_, &occupancy_,
        &semantic_, &objects_, &grid_, &referee_}) {
    if (p->getNumSubscribers() < n) return false;
  }
  return true;
}

void InputPublisher::publishGood(int i) {
  const ros::Time stamp(100.0 + i);
  std::vector<geometry_msgs::TransformStamped> tfs(2);
  tfs[0].header.frame_id = "map";
  tfs[0].child_frame_id = "base_link";
  tfs[0].transform.translation.x = 0.1 * i;
  tfs[0].transform.translation.y = 2.0;
  tfs[0].transform.rotation = Yaw(0.5);
  tfs[1].header.frame_id = "base_link";
  tfs[1].child_frame_id = "camera_pan_link";
  tfs[1].transform.translation.z = 1.0;
  tfs[1].transform.rotation = Yaw(-0.25);
  for (auto& t : tfs) t.header.stamp = stamp;
  tf_.sendTransform(tfs);

  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position.x = 0.1 * i;
  odom.pose.pose.orientation = Yaw(0.5);
  odom.twist.twist.linear.x = 0.2;
  odom_.publish(odom);
  odom.header.frame_id = "map";
  gt_.publish(odom);

  asu_msgs::PlannerStatus planner;
  planner.header.stamp = stamp;
  planner.state = "moving";
  planner.total_entropy_nats = 1000.0 - i;
  planner.coverage_fraction = 0.01 * i;
  planner.stage_names = {"entropy", "vsf", "nbv", "astar"};
  planner.stage_ms = {1.0, 2.0, 3.0, 4.0};
  planner.nbv_targets = 3;
  planner.nbv_reached = 2;
  planner_.publish(planner);

  geometry_msgs::PoseStamped nbv;
  nbv.header.stamp = stamp;
  nbv.header.frame_id = "map";
  nbv.pose.position.x = 4.0;
  nbv.pose.position.y = 5.0;
  nbv.pose.orientation = Yaw(1.0);
  nbv_.publish(nbv);

  nav_msgs::Path path;
  path.header = nbv.header;
  for (int k = 0; k <= 500; ++k) {
    geometry_msgs::PoseStamped p;
    p.pose.position.x = 0.01 * k;  // 5 m
    p.pose.orientation.w = 1.0;
    path.poses.push_back(p);
  }
  path_.publish(path);

  diagnostic_msgs::DiagnosticArray diag;
  diag.header.stamp = stamp;
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "fake_node: input";
  status.hardware_id = "none";
  status.level = diagnostic_msgs::DiagnosticStatus::OK;
  status.message = "fine";
  status.values = {Kv("rate_hz/frames", "30"), Kv("latency_ms/work", "2.5"),
                   Kv("dropped/no_transform", std::to_string(i)), Kv("rejected/nan", "0"),
                   Kv("blocks", "42")};
  diag.status.push_back(status);
  diagnostics_.publish(diag);

  asu_msgs::FusionStatus fusion;
  fusion.header.stamp = stamp;
  fusion.frames_integrated = 10 * i;
  fusion.num_blocks = 100;
  fusion_.publish(fusion);
  asu_msgs::OccupancyStatus occupancy;
  occupancy.header.stamp = stamp;
  occupancy.num_free = 1000;
  occupancy_.publish(occupancy);
  asu_msgs::SemanticStatus semantic;
  semantic.header.stamp = stamp;
  semantic.surface_voxels = 500;
  semantic.voxels_per_class.assign(17, 0);
  semantic.voxels_per_class[1] = 500;
  semantic_.publish(semantic);
  asu_msgs::SemanticObjects objects;
  objects.header.stamp = stamp;
  objects.header.frame_id = "map";
  asu_msgs::SemanticObject table;
  table.id = 1;
  table.class_id = 8;
  table.class_name = "table";
  objects.objects.push_back(table);
  objects_.publish(objects);
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = stamp;
  grid.header.frame_id = "map";
  grid.info.resolution = 0.05f;
  grid.info.width = 100;
  grid.info.height = 80;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(8000, 0);
  for (int k = 0; k < 100; ++k) grid.data[k] = 100;
  grid_.publish(grid);
  asu_msgs::CollisionEvent collision;
  collision.header.stamp = stamp;
  collision.object_name = "chair_1";
  collision.total_collisions = static_cast<std::uint32_t>(i);
  collision_.publish(collision);
  asu_msgs::ExplorationScore score;
  score.header.stamp = stamp;
  score.gt_voxels = 1000;
  score.observed_voxels = 10 * i;
  score.correct_voxels = 8 * i;
  score.observed_fraction = 0.01 * i;
  score.correct_fraction = 0.008 * i;
  score.voxel_accuracy = 0.8;
  score.objects_total = 5;
  score.objects_identified = static_cast<std::uint32_t>(i / 5);
  score.distance_m = 0.1 * i;
  score.time_s = i;
  referee_.publish(score);
}

void InputPublisher::publishMalformed(int i) {
  const ros::Time stamp(100.0 + i);
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = "map";
  t.child_frame_id = "base_link";
  t.transform.translation.x = 1.0;  // rotation left all zero: not a rotation
  tf_.sendTransform(t);
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.pose.pose.position.x = kNaN;
  odom.pose.pose.orientation.w = 1.0;
  odom_.publish(odom);
  gt_.publish(odom);
  geometry_msgs::PoseStamped nbv;
  nbv.pose.position.y = std::numeric_limits<double>::infinity();
  nbv.pose.orientation.w = 1.0;
  nbv_.publish(nbv);
  nav_msgs::Path path;
  path.poses.resize(3);
  for (auto& p : path.poses) p.pose.orientation.w = 1.0;
  path.poses[1].pose.position.x = kNaN;
  path_.publish(path);
  asu_msgs::PlannerStatus planner;
  planner.stage_names = {"a", "b"};
  planner.stage_ms = {1.0};
  planner_.publish(planner);
  diagnostics_.publish(diagnostic_msgs::DiagnosticArray());
  diagnostic_msgs::DiagnosticArray bad;
  bad.status.resize(2);
  bad.status[0].level = 0;  // no name
  bad.status[1].name = "weird";
  bad.status[1].level = 9;
  diagnostics_.publish(bad);
  nav_msgs::OccupancyGrid grid;
  grid.info.width = 10;
  grid.info.height = 10;
  grid.info.resolution = 0.05f;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(99, 0);
  grid_.publish(grid);
  asu_msgs::ExplorationScore score;
  score.gt_voxels = 10;
  score.observed_voxels = 20;  // more observed than there are
  referee_.publish(score);
  score.observed_voxels = 5;
  score.voxel_accuracy = kNaN;
  referee_.publish(score);
}

void InputPublisher::publishPlanner(double entropy_nats) {
  asu_msgs::PlannerStatus planner;
  planner.header.stamp = ros::Time(1.0);
  planner.state = "planning";
  planner.total_entropy_nats = entropy_nats;
  planner_.publish(planner);
}

DiagnosticsWatcher::DiagnosticsWatcher(ros::NodeHandle nh) {
  sub_ = nh.subscribe("/diagnostics", 100, &DiagnosticsWatcher::onArray, this);
}

void DiagnosticsWatcher::onArray(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& s : msg->status) latest_[s.name] = s;
}

bool DiagnosticsWatcher::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_.count(name) > 0;
}

diagnostic_msgs::DiagnosticStatus DiagnosticsWatcher::get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = latest_.find(name);
  return it == latest_.end() ? diagnostic_msgs::DiagnosticStatus() : it->second;
}

std::string DiagnosticsWatcher::value(const std::string& name, const std::string& key) const {
  for (const auto& kv : get(name).values) {
    if (kv.key == key) return kv.value;
  }
  return "";
}

UdpmCollector::UdpmCollector(const std::string& url) : lcm_(url), good_(lcm_.good()) {
  if (!good_) return;
  lcm_.subscribe("ASU_.*", &UdpmCollector::onMessage, this);
  thread_ = std::thread([this] {
    while (!stop_) lcm_.handleTimeout(50);
  });
}

UdpmCollector::~UdpmCollector() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void UdpmCollector::onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  DecodedMessage m;
  if (!Decode(rbuf->data, static_cast<int>(rbuf->data_size), &m).ok()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  messages_[channel].push_back(std::move(m));
}

std::vector<DecodedMessage> UdpmCollector::on(const std::string& channel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = messages_.find(channel);
  return it == messages_.end() ? std::vector<DecodedMessage>() : it->second;
}

size_t UdpmCollector::count(const std::string& channel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = messages_.find(channel);
  return it == messages_.end() ? 0 : it->second.size();
}

}  // namespace asu::telemetry::rostest
