// The image path of asu_semantic_bench (issue #19, the paper's 2-D module): every `every`-th
// survey frame through the 2-D network (asu_semantic/image_model.h), its probabilities pooled into
// the voxels (view_pooling.h), and the final 3-D map's distributions combined with them at read
// time (CombineViewEvidence) for each weight: the combined labels scored like the 3-D ones
// (AddMapConfusion's targets), and the 2-D cost. The 3-D map itself is never changed, so the
// 3-D-only figures are those of a run without the image path, and weight 0 reproduces them.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_eval/confusion_matrix.h"
#include "asu_eval/label_targets.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/image_model.h"
#include "asu_semantic/semantic_map.h"
#include "asu_semantic/view_pooling.h"
#include "asu_sim/renderer.h"

namespace asu::semantic {

// What the bench was asked for (--image-model, --image-every, --image-weights, --image-pooling).
struct ImageFusionSetup {
  std::shared_ptr<ImageModel> model;  // null with oracle
  std::string model_path;
  // The renderer's ground-truth class image instead of the model: per cell the histogram of its
  // pixels' classes (the image path's upper bound with perfect 2-D labels; evaluation only).
  bool oracle = false;
  int every = 5;  // run the 2-D model on frames 0, every, 2 * every, ...
  std::vector<double> weights = {0.0, 0.5, 1.0, 2.0};
  ViewPoolingMode mode = ViewPoolingMode::kMean;
};

// Figures of one or more scenes (merge() pools them).
struct ImageFusionFigures {
  std::vector<double> weights;
  std::vector<ConfusionMatrix> combined;  // per weight: every target voxel
  // The target voxels with image evidence (own voxel or a neighbour, pooledNear): the argmax of
  // the pooled distribution alone, and the 3-D map's label on the same voxels.
  ConfusionMatrix image_only, three_d_on_covered;
  std::size_t target_voxels = 0, covered_own = 0, covered_neighbour = 0;
  std::vector<double> image_ms, pooling_ms;  // per image: 2-D network, pooling
  std::size_t cells_used = 0, cells_invalid = 0, cells_out_of_range = 0;
  std::size_t max_memory_bytes = 0, max_pooled_voxels = 0, max_pooled_blocks = 0;

  void merge(const ImageFusionFigures& other);
  // [{weight, voxel_accuracy, mean_iou, per_class_iou}] in the order of the weights.
  nlohmann::json weightsJson() const;
  // Coverage, the image-only figures, costs and memory; setup's model, cadence and pooling.
  nlohmann::json statsJson(const ImageFusionSetup& setup) const;
  // One line per weight and the costs, indented.
  std::string summary() const;
};

// One scene: frames in, then the final map scored.
class SceneImageFusion {
 public:
  SceneImageFusion(const ImageFusionSetup& setup, const fusion::TsdfConfig& tsdf);
  // Frame i of the survey (its depth as fused, its RGB, the camera and the pose it was fused
  // with): run and pooled when i % every == 0. Errors name the frame.
  Status addFrame(int i, const sim::RenderedFrame& frame, const PinholeCamera& camera,
                  const Isometry3d& T_map_optical);
  // The final map's target voxels, combined for every weight, into *figures (with this scene's
  // costs and memory).
  void score(const fusion::TsdfVolume& volume, const SemanticMap& map,
             const GroundTruthLookup& lookup, ImageFusionFigures* figures) const;
  const ViewPooling& pooling() const { return pooling_; }

 private:
  const ImageFusionSetup& setup_;
  ViewPooling pooling_;
  std::vector<float> prob_;
  ImageFusionFigures costs_;  // image_ms, pooling_ms, cells
};

}  // namespace asu::semantic
