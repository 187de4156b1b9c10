// Reads the semantic node's private parameters into the core configs. Parameter names are the
// config field names where there is one (~max_batch_blocks, ~num_threads, ...), so that a
// validate() message names the parameter. A bad value stops the node at start-up.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_semantic/object_tracker.h"
#include "asu_semantic/semantic_map.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

struct SemanticNodeParams {
  SemanticModelConfig
      model;  // ~model_path (default: DefaultModelPath()), ~max_batch_blocks, ~num_threads
  SemanticMapConfig map;          // ~max_blocks_per_update (0 = all dirty blocks),
                                  // ~relabel_min_input_change (the change gate)
  // ~object_min_voxels, ~object_min_confidence (defaults: TunedObjectTrackerConfig())
  ObjectTrackerConfig objects = TunedObjectTrackerConfig();
  double update_period_s = 0.5;   // the update timer (ROS time: sim time under /use_sim_time)
  bool publish_cloud = true;      // semantic/cloud on or off
  double cloud_period_s = 2.0;    // semantic/cloud at most this often
  double objects_period_s = 1.0;  // objects recomputed at most this often, after an update
  std::string frame_id = "map";   // frame of everything published (the TSDF's frame)

  // model.num_threads = 2, model.path = DefaultModelPath(),
  // map = NodeSemanticMapConfig()
  SemanticNodeParams();
};

// The shipped model: <asu_semantic package>/model/semnet_v1.onnx as found by rospack (the source
// folder in a devel space, share/asu_semantic in an install), or ASU_SEMANTIC_MODEL_DIR (the
// source folder at build time) when the package is not on ROS_PACKAGE_PATH.
std::string DefaultModelPath();

// Fills params from the private node handle; returns an error naming the parameter. The model
// file itself is checked by SemanticModel::Load.
Status LoadSemanticNodeParams(const ros::NodeHandle& nh_private, SemanticNodeParams* params);

}  // namespace asu::semantic
