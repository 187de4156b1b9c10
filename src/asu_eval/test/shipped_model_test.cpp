// The shipped model (model/semnet_v1.onnx) labels a house of the test split (never trained on)
// above a fixed accuracy floor. The benchmark (scripts/bench_semantic.sh) measures the real
// figures on the whole test split; this floor only catches a broken or swapped model.
#include <gtest/gtest.h>

#include <cstdio>

#include "asu_eval/bench_map_eval.h"
#include "asu_eval/bench_scene.h"
#include "asu_semantic/semantic_map.h"
#include "asu_sim/ground_truth.h"

namespace asu::semantic {
namespace {

// Set below the shipped model's measured accuracy on this house (see the model card).
constexpr double kAccuracyFloor = 0.80;

TEST(ShippedModel, LabelsATestHouseAboveTheFloor) {
  SemanticModelConfig model_config;
  model_config.path = std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_v1.onnx";
  std::unique_ptr<SemanticModel> loaded;
  const Status load = SemanticModel::Load(model_config, &loaded);
  ASSERT_TRUE(load.ok()) << load.message();
  DatasetExportConfig config;  // the training settings (frames shortened)
  config.frames = 400;
  config.snapshot_frames = {400};
  BenchScene scene;
  const Status made = MakeHouseBenchScene(config, 3000, &scene);  // the first test seed
  ASSERT_TRUE(made.ok()) << made.message();
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  const Status fused = FuseWholeSurvey(scene, &volume);
  ASSERT_TRUE(fused.ok()) << fused.message();
  SemanticMap map(std::shared_ptr<SemanticModel>(std::move(loaded)), SemanticMapConfig());
  map.markAll(volume);
  ASSERT_TRUE(map.update(volume, nullptr).ok());
  const GroundTruthLookup lookup(sim::ComputeGroundTruth(scene.scene, volume.config().voxel_size_m));
  ConfusionMatrix confusion;
  const MapConfusionStats stats = AddMapConfusion(volume, map, lookup, &confusion);
  ASSERT_GT(stats.target_voxels, 20000u);
  EXPECT_EQ(stats.unlabelled_targets, 0u);
  std::printf("shipped model on test house 3000 (400 frames): voxel accuracy %.4f, mean IoU %.4f\n",
              confusion.accuracy(), confusion.meanIou());
  EXPECT_GE(confusion.accuracy(), kAccuracyFloor) << "mean IoU " << confusion.meanIou();
  EXPECT_GE(confusion.iou(ToId(SemanticClass::kWall)), 0.5);
  EXPECT_GE(confusion.iou(ToId(SemanticClass::kFloor)), 0.5);
}

}  // namespace
}  // namespace asu::semantic
