// Object instances from labelled voxels ("the number of identified objects"), with ids kept
// stable across map updates so a node can update or delete one marker per object.
//
// Each update takes the labelled surface voxels of the whole map. Voxels of object classes are
// grouped into connected components (6-, 18- or 26-connectivity) of one class; components with
// fewer than min_voxels voxels, or a mean confidence below min_confidence, are dropped. Ids are
// carried over from the previous update:
//   1. Voxel overlap: previous instances are visited in ascending id order (oldest first); each
//      gives its id to the not yet matched component of its class with which it shares the most
//      voxels (ties: the component whose first voxel comes first in (x, y, z) lexicographic
//      index order). So a split keeps the id on the part with the largest overlap, and a merge
//      keeps the oldest id of the instances it joins.
//   2. Box fallback: components sharing no voxel with any previous instance may take the id of a
//      previous instance of the same class that shares no voxel with any component, when their
//      boxes have IoU >= fallback_box_iou (greedy by descending IoU; ties: smaller id first).
//   3. Every other component gets a new id (1, 2, ... never reused), in the order of their first
//      voxels (lexicographic index order).
// Previous instances left without a component are removed. The result does not depend on the
// order of the input voxels.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"

namespace asu::semantic {

using ObjectId = std::uint32_t;

// One labelled voxel of the map: its class and the probability of that class, in [0, 1].
struct LabeledVoxel {
  VoxelIndex index;
  ClassId class_id = 0;
  float confidence = 0.0f;
};

// Every class except unlabeled, wall, floor and ceiling (door and furniture: ids 4..16).
std::vector<ClassId> DefaultObjectClasses();

struct ObjectTrackerConfig {
  std::vector<ClassId> object_classes = DefaultObjectClasses();  // unique, in 1..kNumClasses-1
  int min_voxels = 40;            // smaller components are not objects (>= 1)
  // Components whose mean voxel confidence is below this are not objects either (in [0, 1]):
  // small misclassified patches on walls and furniture are mostly of low confidence.
  float min_confidence = 0.0f;
  int connectivity = 26;          // 6 (faces), 18 (faces, edges) or 26 (faces, edges, corners)
  double fallback_box_iou = 0.3;  // in (0, 1]; see step 2 above

  // Ok, or an error naming the offending field.
  Status validate() const;
};

// The filter the node and the benchmark use: min_voxels 120, min_confidence 0.7, chosen on the
// validation houses (2000-2003, never the test houses) with asu_semantic_object_sweep: object
// precision 0.89 and recall 0.90 there, against 0.62 and 0.92 for the plain defaults.
ObjectTrackerConfig TunedObjectTrackerConfig();

struct ObjectInstance {
  ObjectId id = 0;
  ClassId class_id = 0;
  int num_voxels = 0;
  // Union of the voxels' cubes in the map frame: min = min index * s, max = (max index + 1) * s.
  Eigen::AlignedBox3d box_map_m;
  Eigen::Vector3d centroid_map_m = Eigen::Vector3d::Zero();  // mean of the voxel centres
  float confidence = 0.0f;                                   // mean voxel confidence
  std::uint64_t first_seen_update = 0;    // update number (1 = the first update) that made it
  std::uint64_t last_changed_update = 0;  // last update that added it or changed it
};

// The outcome of one update. Id lists are sorted ascending.
struct ObjectUpdate {
  std::uint64_t update_number = 0;        // 1 for the first update since construction/reset
  std::vector<ObjectInstance> instances;  // every current instance, sorted by id
  std::vector<ObjectId> added_ids;        // new this update
  std::vector<ObjectId> removed_ids;      // present before, gone now (delete their markers)
  // Kept ids whose voxel set or mean confidence changed (added ids are not listed here).
  std::vector<ObjectId> changed_ids;
  int num_object_voxels = 0;       // input voxels of object classes
  int num_components = 0;          // connected components found, dropped ones included
  int num_dropped_components = 0;  // components below min_voxels or min_confidence
};

// Intersection over union of two axis-aligned boxes; 0 when either is empty or they are
// disjoint, 0 when both are degenerate (zero volume).
double Box3dIou(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b);

class ObjectTracker {
 public:
  // The config must be valid (asserted); check validate() where it is read.
  explicit ObjectTracker(const ObjectTrackerConfig& config);

  // Recomputes the instances from all labelled voxels of the map (any order). Errors, which leave
  // the tracker unchanged: voxel_size_m not positive and finite or different from the previous
  // update's; a class id >= kNumClasses or a confidence not in [0, 1] (any voxel); an index
  // listed twice or a coordinate beyond +-(2^20 - 2) voxels (voxels of object classes, the only
  // ones looked at further). Costs O(n) for the input plus O(m log m) for its m object voxels.
  Status update(const std::vector<LabeledVoxel>& voxels, double voxel_size_m, ObjectUpdate* result);

  // The instances of the last successful update, sorted by id.
  const std::vector<ObjectInstance>& instances() const { return instances_; }
  // The id of the instance holding voxel v after the last update, 0 when none.
  ObjectId instanceAt(const VoxelIndex& v) const;
  std::uint64_t updateCount() const { return update_count_; }
  const ObjectTrackerConfig& config() const { return config_; }
  // Forgets every instance and the voxel size; ids keep counting up (never reused).
  void reset();

 private:
  struct TrackedVoxel {
    std::uint64_t key;  // packed voxel index, see object_tracker.cpp
    ObjectId id;
    ClassId class_id;
  };

  ObjectTrackerConfig config_;
  std::vector<ObjectInstance> instances_;     // sorted by id
  std::vector<TrackedVoxel> tracked_voxels_;  // voxels of instances_, sorted by key
  double voxel_size_m_ = 0.0;                 // 0 until the first update
  std::uint64_t update_count_ = 0;
  ObjectId next_id_ = 1;
};

}  // namespace asu::semantic
