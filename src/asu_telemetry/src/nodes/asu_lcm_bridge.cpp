// rosrun asu_telemetry asu_lcm_bridge: mirrors ROS telemetry to LCM (see README.md for topics,
// channels and parameters).
#include <ros/ros.h>

#include "asu_telemetry/ros/bridge_params.h"
#include "asu_telemetry/ros/bridge_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_lcm_bridge");
  ros::NodeHandle nh, nh_private("~");
  asu::telemetry::BridgeParams params;
  if (asu::Status s = asu::telemetry::LoadBridgeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_lcm_bridge: bad configuration: %s", s.message().c_str());
    return 1;
  }
  auto publisher = std::make_unique<asu::telemetry::TelemetryPublisher>(
      params.publisher, std::make_unique<asu::telemetry::LcmLink>(params.lcm_url));
  asu::telemetry::BridgeServer server(nh, nh_private, params, std::move(publisher));
  ros::spin();
  return 0;
}
