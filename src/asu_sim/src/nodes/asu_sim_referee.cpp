// rosrun asu_sim asu_sim_referee: scores the semantic map against the simulator's ground truth
// (topics and parameters in asu_sim/ros/referee_server.h and the README).
#include <ros/ros.h>

#include <csignal>
#include <memory>

#include "asu_sim/coverage_eval.h"
#include "asu_sim/ros/referee_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_sim_referee");
  // SIGTERM (kill PID) shuts down like SIGINT, so the summary is written on the way out.
  std::signal(SIGTERM, [](int) { ros::requestShutdown(); });
  ros::NodeHandle nh, nh_private("~");
  asu::sim::RefereeParams params;
  if (asu::Status s = asu::sim::LoadRefereeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_sim_referee: bad configuration: %s", s.message().c_str());
    return 1;
  }
  asu::sim::GroundTruthGrid gt;
  if (asu::Status s = asu::sim::FetchGroundTruth(nh, params, &gt); !s.ok()) {
    ROS_WARN("asu_sim_referee: %s", s.message().c_str());
    return 0;
  }
  auto evaluator = std::make_unique<asu::sim::CoverageEvaluator>(gt, params.coverage);
  ROS_INFO("asu_sim_referee: ground truth of %zu voxels (%.3g m), %u objects; scoring at %.3g Hz",
           gt.voxels.size(), gt.voxel_size_m, evaluator->numObjects(), params.rate_hz);
  asu::sim::RefereeServer server(nh, params, std::move(evaluator));
  ros::spin();
  if (asu::Status s = server.writeSummary(); !s.ok()) {
    ROS_ERROR("asu_sim_referee: ~summary_path: %s", s.message().c_str());
  }
  return 0;
}
