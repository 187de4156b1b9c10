// Object-level evaluation against the simulator's ground truth: ground-truth instances as boxes,
// one-to-one matching of predicted instances (ObjectTracker) by 3-D box IoU, and the paper's
// "number of identified objects" counted on voxel labels.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_semantic/object_tracker.h"  // ObjectInstance, Box3dIou, DefaultObjectClasses
#include "asu_sim/ground_truth.h"

namespace asu::semantic {

struct ObjectEvalConfig {
  std::vector<ClassId> object_classes = DefaultObjectClasses();  // unique, in 1..kNumClasses-1
  int min_gt_voxels = 40;  // smaller ground-truth instances are not counted (>= 1)

  // Ok, or an error naming the offending field.
  Status validate() const;
};

struct GroundTruthObject {
  InstanceId instance_id = 0;
  ClassId class_id = 0;
  int num_voxels = 0;
  Eigen::AlignedBox3d box_map_m;  // union of the voxels' cubes, as ObjectInstance::box_map_m
};

// The ground-truth instances: voxels grouped by instance id (0 = none, skipped), the class being
// the most frequent class among the instance's voxels (ties: the smaller id; in simulator ground
// truth all voxels of an instance share its class); only object classes, only instances with at
// least min_gt_voxels voxels. Sorted by instance id. The config must be valid (asserted).
std::vector<GroundTruthObject> GroundTruthObjects(const sim::GroundTruthGrid& grid,
                                                  const ObjectEvalConfig& config = {});

struct ObjectCounts {
  int predicted = 0;
  int ground_truth = 0;
  int true_positives = 0;
};

struct ObjectMatch {
  ObjectId predicted_id = 0;
  InstanceId ground_truth_id = 0;
  double iou = 0.0;
};

struct ObjectMatchResult {
  ObjectCounts total;
  std::array<ObjectCounts, kNumClasses> per_class{};  // indexed by class id
  std::vector<ObjectMatch> matches;                   // in the order they were made
  // tp / predicted. With nothing predicted: 1.0 when there is also nothing true (nothing to
  // find, nothing wrong), else 0.0.
  double precision = 1.0;
  // tp / ground truth; 1.0 when there is no ground truth (nothing missed).
  double recall = 1.0;
};

// Precision and recall by the rule documented on ObjectMatchResult.
double ObjectPrecision(const ObjectCounts& counts);
double ObjectRecall(const ObjectCounts& counts);

// Greedy one-to-one matching: among the pairs of one class with Box3dIou >= iou_threshold, by
// descending IoU (ties: smaller ground-truth id, then smaller predicted id), a pair is a true
// positive when neither side is matched yet. Predicted and true objects of any class count (a
// caller filters classes beforehand if it wants). iou_threshold must be in (0, 1] (asserted).
ObjectMatchResult MatchObjects(const std::vector<ObjectInstance>& predicted,
                               const std::vector<GroundTruthObject>& ground_truth,
                               double iou_threshold = 0.25);

// The predicted label of a voxel: true and *class_id set when the voxel has one, else false.
using VoxelLabelLookup = std::function<bool(const VoxelIndex&, ClassId*)>;

// A lookup over a map of labels (the map must outlive the function).
VoxelLabelLookup LabelLookupFromMap(
    const std::unordered_map<VoxelIndex, ClassId, IndexHash>& labels);

struct IdentifiedObjects {
  int ground_truth = 0;  // ground-truth objects considered (GroundTruthObjects)
  int identified = 0;    // of them, the ones identified
  std::array<int, kNumClasses> ground_truth_per_class{};  // indexed by class id
  std::array<int, kNumClasses> identified_per_class{};
  std::vector<InstanceId> identified_ids;  // sorted
};

// The paper's "identified objects": ground-truth objects (GroundTruthObjects(grid, config)) of
// which at least half of the ground-truth voxels carry the object's class in the predicted
// labels, looked up at exactly the ground-truth voxel. Unobserved ground-truth voxels count as
// not labelled, so an object must also have been seen for the most part.
IdentifiedObjects CountIdentifiedObjects(const sim::GroundTruthGrid& grid,
                                         const VoxelLabelLookup& predicted_label,
                                         const ObjectEvalConfig& config = {});

}  // namespace asu::semantic
