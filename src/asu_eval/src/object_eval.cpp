#include "asu_eval/object_eval.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <tuple>

namespace asu::semantic {
namespace {

struct InstanceAccumulator {
  std::array<int, kNumClasses> class_counts{};  // ids beyond the catalog count as unlabeled
  int num_voxels = 0;
  VoxelIndex min_index = VoxelIndex::Constant(0);
  VoxelIndex max_index = VoxelIndex::Constant(0);
};

}  // namespace

Status ObjectEvalConfig::validate() const {
  if (object_classes.empty()) return Status::Error("object_classes: must not be empty");
  std::array<bool, kNumClasses> seen{};
  for (const ClassId c : object_classes) {
    if (c == 0 || c >= kNumClasses)
      return Status::Error("object_classes: class id " + std::to_string(c) + " not in 1.." +
                           std::to_string(kNumClasses - 1));
    if (seen[c]) return Status::Error("object_classes: class id " + std::to_string(c) + " twice");
    seen[c] = true;
  }
  if (min_gt_voxels < 1) return Status::Error("min_gt_voxels: must be >= 1");
  return Status::Ok();
}

std::vector<GroundTruthObject> GroundTruthObjects(const sim::GroundTruthGrid& grid,
                                                  const ObjectEvalConfig& config) {
  assert(config.validate().ok());
  std::unordered_map<InstanceId, InstanceAccumulator> instances;
  for (const sim::LabeledVoxel& v : grid.voxels) {
    if (v.instance_id == 0) continue;
    InstanceAccumulator& acc = instances[v.instance_id];
    if (acc.num_voxels == 0) acc.min_index = acc.max_index = v.index;
    ++acc.num_voxels;
    ++acc.class_counts[v.class_id < kNumClasses ? v.class_id : 0];
    acc.min_index = acc.min_index.cwiseMin(v.index);
    acc.max_index = acc.max_index.cwiseMax(v.index);
  }
  std::array<bool, kNumClasses> is_object{};
  for (const ClassId c : config.object_classes) is_object[c] = true;
  const double s = grid.voxel_size_m;
  std::vector<GroundTruthObject> objects;
  for (const auto& [id, acc] : instances) {
    const auto majority = std::max_element(acc.class_counts.begin(), acc.class_counts.end());
    const ClassId class_id = static_cast<ClassId>(majority - acc.class_counts.begin());
    if (!is_object[class_id] || acc.num_voxels < config.min_gt_voxels) continue;
    GroundTruthObject o;
    o.instance_id = id;
    o.class_id = class_id;
    o.num_voxels = acc.num_voxels;
    o.box_map_m = Eigen::AlignedBox3d(acc.min_index.cast<double>() * s,
                                      (acc.max_index.cast<double>() + Eigen::Vector3d::Ones()) * s);
    objects.push_back(o);
  }
  std::sort(objects.begin(), objects.end(),
            [](const GroundTruthObject& a, const GroundTruthObject& b) {
              return a.instance_id < b.instance_id;
            });
  return objects;
}

double ObjectPrecision(const ObjectCounts& counts) {
  if (counts.predicted == 0) return counts.ground_truth == 0 ? 1.0 : 0.0;
  return static_cast<double>(counts.true_positives) / counts.predicted;
}

double ObjectRecall(const ObjectCounts& counts) {
  if (counts.ground_truth == 0) return 1.0;
  return static_cast<double>(counts.true_positives) / counts.ground_truth;
}

ObjectMatchResult MatchObjects(const std::vector<ObjectInstance>& predicted,
                               const std::vector<GroundTruthObject>& ground_truth,
                               double iou_threshold) {
  assert(iou_threshold > 0.0 && iou_threshold <= 1.0);
  ObjectMatchResult result;
  for (const ObjectInstance& p : predicted) {
    ++result.total.predicted;
    if (p.class_id < kNumClasses) ++result.per_class[p.class_id].predicted;
  }
  for (const GroundTruthObject& g : ground_truth) {
    ++result.total.ground_truth;
    if (g.class_id < kNumClasses) ++result.per_class[g.class_id].ground_truth;
  }
  struct Candidate {
    double iou;
    std::size_t gt;
    std::size_t pred;
  };
  std::vector<Candidate> candidates;
  for (std::size_t g = 0; g < ground_truth.size(); ++g)
    for (std::size_t p = 0; p < predicted.size(); ++p) {
      if (predicted[p].class_id != ground_truth[g].class_id) continue;
      const double iou = Box3dIou(predicted[p].box_map_m, ground_truth[g].box_map_m);
      if (iou >= iou_threshold) candidates.push_back({iou, g, p});
    }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return std::make_tuple(-a.iou, ground_truth[a.gt].instance_id, predicted[a.pred].id) <
           std::make_tuple(-b.iou, ground_truth[b.gt].instance_id, predicted[b.pred].id);
  });
  std::vector<bool> gt_matched(ground_truth.size(), false), pred_matched(predicted.size(), false);
  for (const Candidate& c : candidates) {
    if (gt_matched[c.gt] || pred_matched[c.pred]) continue;
    gt_matched[c.gt] = pred_matched[c.pred] = true;
    result.matches.push_back({predicted[c.pred].id, ground_truth[c.gt].instance_id, c.iou});
    ++result.total.true_positives;
    if (ground_truth[c.gt].class_id < kNumClasses)
      ++result.per_class[ground_truth[c.gt].class_id].true_positives;
  }
  result.precision = ObjectPrecision(result.total);
  result.recall = ObjectRecall(result.total);
  return result;
}

VoxelLabelLookup LabelLookupFromMap(
    const std::unordered_map<VoxelIndex, ClassId, IndexHash>& labels) {
  return [&labels](const VoxelIndex& v, ClassId* class_id) {
    const auto it = labels.find(v);
    if (it == labels.end()) return false;
    *class_id = it->second;
    return true;
  };
}

IdentifiedObjects CountIdentifiedObjects(const sim::GroundTruthGrid& grid,
                                         const VoxelLabelLookup& predicted_label,
                                         const ObjectEvalConfig& config) {
  const std::vector<GroundTruthObject> objects = GroundTruthObjects(grid, config);
  std::unordered_map<InstanceId, std::size_t> position;
  for (std::size_t i = 0; i < objects.size(); ++i) position[objects[i].instance_id] = i;
  std::vector<int> labelled(objects.size(), 0);
  for (const sim::LabeledVoxel& v : grid.voxels) {
    const auto it = position.find(v.instance_id);
    if (it == position.end()) continue;
    ClassId predicted = 0;
    if (predicted_label(v.index, &predicted) && predicted == objects[it->second].class_id)
      ++labelled[it->second];
  }
  IdentifiedObjects result;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ClassId c = objects[i].class_id;
    ++result.ground_truth;
    ++result.ground_truth_per_class[c];
    if (2 * labelled[i] < objects[i].num_voxels) continue;
    ++result.identified;
    ++result.identified_per_class[c];
    result.identified_ids.push_back(objects[i].instance_id);
  }
  return result;
}

}  // namespace asu::semantic
