// A scene of the semantic benchmark surveyed whole, labelled once and scored: what the foreign
// worlds and the held-out-model split of asu_semantic_bench measure (no online updates, no
// windows: a full recompute of the final volume equals the online map, semantic_map.h).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <unordered_set>

#include "asu_core/class_catalog.h"
#include "asu_eval/bench_image_fusion.h"
#include "asu_eval/bench_map_eval.h"
#include "asu_eval/bench_scene.h"
#include "asu_eval/confusion_matrix.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

struct ScanScore {
  ConfusionMatrix confusion;         // every target voxel
  ConfusionMatrix subset_confusion;  // the target voxels whose instance is in the subset
  MapConfusionStats stats;
  std::size_t blocks = 0;
  double fuse_seconds = 0.0, label_seconds = 0.0, score_seconds = 0.0;
};

// Fuses every frame of the scene's survey (FuseWholeSurvey), labels the volume once (markAll +
// update with `model`) and scores it against the ground truth (AddMapConfusion); the target
// voxels of the instances in `subset` are also counted into subset_confusion. Errors name the
// step. With `image` (bench_image_fusion.h), the survey's frames also go through the image path
// and the combined figures are added to *image_figures; the 3-D figures stay the same.
Status ScoreWholeScan(const BenchScene& scene, const std::shared_ptr<SemanticModel>& model,
                      const std::unordered_set<InstanceId>& subset, ScanScore* out,
                      const ImageFusionSetup* image = nullptr,
                      ImageFusionFigures* image_figures = nullptr);

// The instances with at least one mesh part: the furniture models of a model library (the
// generator builds its own furniture from boxes, cylinders and spheres).
std::unordered_set<InstanceId> MeshInstances(const sim::Scene& scene);

// Per class: true voxels, predicted voxels, IoU (classes neither true nor predicted left out),
// one line each, indented, after a title line.
std::string ClassTable(const std::string& title, const ConfusionMatrix& cm);

}  // namespace asu::semantic
