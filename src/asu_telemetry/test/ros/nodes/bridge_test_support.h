// Shared by the bridge's rostest nodes: the ROS inputs the bridge mirrors (good and malformed),
// a watcher of the bridge's own /diagnostics, an LCM udpm collector, stopping a node.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "asu_telemetry/message_codec.h"

namespace asu::telemetry::rostest {

// Spins until done() or timeout; true when done.
bool WaitUntil(const std::function<bool()>& done, double timeout_s);

// Asks a node to shut down through its XML-RPC API (as rosnode kill does) and waits until it has
// unregistered; true when it is gone.
bool ShutdownNode(const std::string& name, double timeout_s);

// Waits until no process on this machine holds path open (a node unregisters from the master
// before its destructors flush and close its files); true when closed within timeout_s.
bool WaitUntilFileClosed(const std::string& path, double timeout_s);

// Publishes what the bridge subscribes. Poses follow x = 0.1 * i.
class InputPublisher {
 public:
  explicit InputPublisher(ros::NodeHandle nh);
  bool connected(size_t min_subscribers = 1) const;  // every topic has a subscriber
  void publishGood(int i);
  // NaN odometry, ground truth and NBV, a zero quaternion on tf, a path with a NaN pose, planner
  // stage arrays of different lengths, an empty DiagnosticArray, a status without a name or
  // with level 9, a grid whose data is too short, referee scores with more observed than
  // ground-truth voxels and with a NaN accuracy.
  void publishMalformed(int i);
  // Planner status with total_entropy_nats = value (the rate-limit test).
  void publishPlanner(double entropy_nats);

 private:
  ros::NodeHandle nh_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher odom_, gt_, collision_, planner_, nbv_, path_, diagnostics_, fusion_, occupancy_,
      semantic_, objects_, grid_, referee_;
};

// The latest status of every name on /diagnostics.
class DiagnosticsWatcher {
 public:
  explicit DiagnosticsWatcher(ros::NodeHandle nh);
  bool has(const std::string& name) const;
  diagnostic_msgs::DiagnosticStatus get(const std::string& name) const;
  // Value of key in the latest status of name ("" if absent).
  std::string value(const std::string& name, const std::string& key) const;

 private:
  void onArray(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg);
  ros::Subscriber sub_;
  mutable std::mutex mutex_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> latest_;
};

// Receives every ASU_* message over udpm on a thread of its own.
class UdpmCollector {
 public:
  explicit UdpmCollector(const std::string& url);
  ~UdpmCollector();
  bool good() const { return good_; }
  std::vector<DecodedMessage> on(const std::string& channel) const;
  size_t count(const std::string& channel) const;

 private:
  void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  lcm::LCM lcm_;
  bool good_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<DecodedMessage>> messages_;
  std::thread thread_;
};

}  // namespace asu::telemetry::rostest
