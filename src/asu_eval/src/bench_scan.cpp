#include "asu_eval/bench_scan.h"

#include <cstdio>

#include "asu_core/timing.h"
#include "asu_semantic/semantic_map.h"
#include "asu_sim/ground_truth.h"

namespace asu::semantic {

Status ScoreWholeScan(const BenchScene& scene, const std::shared_ptr<SemanticModel>& model,
                      const std::unordered_set<InstanceId>& subset, ScanScore* out,
                      const ImageFusionSetup* image, ImageFusionFigures* image_figures) {
  *out = ScanScore();
  Stopwatch fw;
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  std::unique_ptr<SceneImageFusion> fusion;
  SurveyFrameCallback on_frame;
  if (image) {
    fusion = std::make_unique<SceneImageFusion>(*image, volume.config());
    on_frame = [&](int i, const sim::RenderedFrame& frame, const Isometry3d& T_map_optical) {
      return fusion->addFrame(i, frame, scene.render.camera, T_map_optical);
    };
  }
  if (Status s = FuseWholeSurvey(scene, &volume, on_frame); !s.ok()) {
    return Status::Error("fuse: " + s.message());
  }
  out->fuse_seconds = fw.elapsedMs() / 1000.0;
  out->blocks = volume.numBlocks();
  Stopwatch lw;
  SemanticMap map(model, SemanticMapConfig());
  map.markAll(volume);
  if (Status s = map.update(volume, nullptr); !s.ok()) {
    return Status::Error("label: " + s.message());
  }
  out->label_seconds = lw.elapsedMs() / 1000.0;
  Stopwatch sw;
  const GroundTruthLookup lookup(
      sim::ComputeGroundTruth(scene.scene, volume.config().voxel_size_m));
  std::vector<ObservedTarget> targets;
  out->stats = AddMapConfusion(volume, map, lookup, &out->confusion, &targets);
  for (const ObservedTarget& t : targets) {
    if (subset.count(t.instance_id)) out->subset_confusion.add(t.class_id, t.predicted);
  }
  if (fusion && image_figures) fusion->score(volume, map, lookup, image_figures);
  out->score_seconds = sw.elapsedMs() / 1000.0;
  return Status::Ok();
}

std::unordered_set<InstanceId> MeshInstances(const sim::Scene& scene) {
  std::unordered_set<InstanceId> out;
  for (const sim::SceneObject& o : scene.objects) {
    for (const sim::Part& p : o.parts) {
      if (p.shape == sim::ShapeType::kMesh) {
        out.insert(o.instance_id);
        break;
      }
    }
  }
  return out;
}

std::string ClassTable(const std::string& title, const ConfusionMatrix& cm) {
  std::string out = title + "\n";
  char line[160];
  std::snprintf(line, sizeof(line), "    %-16s %10s %10s %7s\n", "class", "true", "predicted",
                "IoU");
  out += line;
  for (ClassId c = 0; c < kNumClasses; ++c) {
    std::uint64_t predicted = 0;
    for (ClassId t = 0; t < kNumClasses; ++t) predicted += cm.count(t, c);
    const std::uint64_t truth = cm.truthCount(c);
    if (truth == 0 && predicted == 0) continue;
    std::snprintf(line, sizeof(line), "    %-16s %10llu %10llu %7.3f\n", ClassName(c),
                  static_cast<unsigned long long>(truth),
                  static_cast<unsigned long long>(predicted), cm.iou(c));
    out += line;
  }
  return out;
}

}  // namespace asu::semantic
