// rosrun asu_fusion asu_fusion_node: TSDF fusion (see README.md for topics, parameters, services).
#include <ros/ros.h>

#include "asu_fusion/ros/fusion_params.h"
#include "asu_fusion/ros/fusion_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_fusion");
  ros::NodeHandle nh, nh_private("~");
  asu::fusion::FusionNodeParams params;
  if (asu::Status s = asu::fusion::LoadFusionNodeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_fusion: bad configuration: %s", s.message().c_str());
    return 1;
  }
  auto volume = std::make_unique<asu::fusion::TsdfVolume>(params.tsdf);
  asu::fusion::FusionServer server(nh, nh_private, params, std::move(volume));
  ros::spin();
  return 0;
}
