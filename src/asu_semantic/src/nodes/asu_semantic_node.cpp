// rosrun asu_semantic asu_semantic_node: per-voxel semantic labels of the TSDF volume (see
// README.md for topics and parameters).
#include <ros/ros.h>

#include "asu_semantic/ros/semantic_params.h"
#include "asu_semantic/ros/semantic_server.h"
#include "asu_semantic/semantic_model.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_semantic");
  ros::NodeHandle nh, nh_private("~");
  asu::semantic::SemanticNodeParams params;
  if (asu::Status s = asu::semantic::LoadSemanticNodeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_semantic: bad configuration: %s", s.message().c_str());
    return 1;
  }
  std::unique_ptr<asu::semantic::SemanticModel> model;
  if (asu::Status s = asu::semantic::SemanticModel::Load(params.model, &model); !s.ok()) {
    ROS_FATAL("asu_semantic: cannot load the model (~model_path): %s", s.message().c_str());
    return 1;
  }
  asu::semantic::SemanticServer server(nh, params, std::move(model));
  ros::spin();
  return 0;
}
