#include "asu_semantic/ros/semantic_params.h"

#include <ros/package.h>

#include <cmath>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::semantic {

using ros_common::ReadCountParam;
using ros_common::ReadParam;

namespace {

Status CheckPeriod(const char* name, double period_s) {
  if (!(period_s > 0.0 && period_s <= 3600.0)) {
    return Status::Error(std::string("parameter ~") + name + " must be in (0, 3600] s, got " +
                         std::to_string(period_s));
  }
  return Status::Ok();
}

}  // namespace

SemanticNodeParams::SemanticNodeParams() {
  model.path = DefaultModelPath();
  model.num_threads = 2;
  map = NodeSemanticMapConfig();
}

std::string DefaultModelPath() {
  const std::string package_dir = ros::package::getPath("asu_semantic");
  const std::string dir = package_dir.empty() ? ASU_SEMANTIC_MODEL_DIR : package_dir + "/model";
  return dir + "/semnet_v1.onnx";
}

Status LoadSemanticNodeParams(const ros::NodeHandle& nh, SemanticNodeParams* p) {
  std::string e;
  const bool ok = ReadParam(nh, "model_path", &p->model.path, &e) &&
                  ReadParam(nh, "max_batch_blocks", &p->model.max_batch_blocks, &e) &&
                  ReadParam(nh, "num_threads", &p->model.num_threads, &e) &&
                  ReadCountParam(nh, "max_blocks_per_update", &p->map.max_blocks_per_update, &e) &&
                  ReadParam(nh, "relabel_min_input_change", &p->map.relabel_min_input_change, &e) &&
                  ReadParam(nh, "update_period_s", &p->update_period_s, &e) &&
                  ReadParam(nh, "publish_cloud", &p->publish_cloud, &e) &&
                  ReadParam(nh, "cloud_period_s", &p->cloud_period_s, &e) &&
                  ReadParam(nh, "objects_period_s", &p->objects_period_s, &e) &&
                  ReadParam(nh, "object_min_voxels", &p->objects.min_voxels, &e) &&
                  ReadParam(nh, "frame_id", &p->frame_id, &e);
  double min_confidence = p->objects.min_confidence;
  if (ok && !ReadParam(nh, "object_min_confidence", &min_confidence, &e)) return Status::Error(e);
  if (!ok) return Status::Error(e);
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0)) {
    return Status::Error("parameter ~object_min_confidence must be in [0, 1], got " +
                         std::to_string(min_confidence));
  }
  p->objects.min_confidence = static_cast<float>(min_confidence);
  // SemanticModelConfig names its fields ("max_batch_blocks: must be in ..."), as do the others.
  if (Status s = p->model.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (Status s = p->map.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (p->objects.min_voxels < 1) {
    return Status::Error("parameter ~object_min_voxels must be >= 1, got " +
                         std::to_string(p->objects.min_voxels));
  }
  if (Status s = p->objects.validate(); !s.ok())
    return Status::Error("parameter ~object_" + s.message());
  if (Status s = CheckPeriod("update_period_s", p->update_period_s); !s.ok()) return s;
  if (Status s = CheckPeriod("cloud_period_s", p->cloud_period_s); !s.ok()) return s;
  if (Status s = CheckPeriod("objects_period_s", p->objects_period_s); !s.ok()) return s;
  if (p->frame_id.empty()) return Status::Error("parameter ~frame_id must not be empty");
  return Status::Ok();
}

}  // namespace asu::semantic
