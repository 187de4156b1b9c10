#include "asu_eval/bench_image_fusion.h"

#include <algorithm>
#include <cstdio>

#include "asu_core/timing.h"
#include "asu_eval/bench_figures.h"
#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

namespace {

nlohmann::json Scores(const ConfusionMatrix& cm) {
  return {{"voxel_accuracy", cm.accuracy()},
          {"mean_iou", cm.meanIou()},
          {"voxels", cm.total()},
          {"per_class_iou", ClassIouJson(cm)}};
}

// Per cell of the 160 x 120 grid the class histogram of its pixels' ground truth (0 = nothing
// seen counts as unlabeled).
Status OracleProbabilities(const sim::RenderedFrame& frame, std::vector<float>* prob) {
  const int f = frame.width_px / kImageWidthPx;
  if (f < 1 || frame.width_px != f * kImageWidthPx || frame.height_px != f * kImageHeightPx ||
      frame.class_id.size() != static_cast<std::size_t>(frame.width_px) * frame.height_px) {
    return Status::Error("oracle: the class image is not a multiple of 160x120");
  }
  prob->assign(static_cast<std::size_t>(kImageCells) * kNumClasses, 0.0f);
  const float w = 1.0f / (f * f);
  for (int v = 0; v < frame.height_px; ++v)
    for (int u = 0; u < frame.width_px; ++u) {
      const int c = std::min<int>(frame.class_id[v * frame.width_px + u], kNumClasses - 1);
      (*prob)[((u / f) + kImageWidthPx * (v / f)) * kNumClasses + c] += w;
    }
  return Status::Ok();
}

ClassId Argmax(const float* p) {
  return static_cast<ClassId>(std::max_element(p, p + kNumClasses) - p);
}

}  // namespace

void ImageFusionFigures::merge(const ImageFusionFigures& o) {
  if (combined.empty()) {
    weights = o.weights;
    combined.resize(o.combined.size());
  }
  for (std::size_t w = 0; w < combined.size() && w < o.combined.size(); ++w) {
    combined[w].merge(o.combined[w]);
  }
  image_only.merge(o.image_only);
  three_d_on_covered.merge(o.three_d_on_covered);
  target_voxels += o.target_voxels;
  covered_own += o.covered_own;
  covered_neighbour += o.covered_neighbour;
  image_ms.insert(image_ms.end(), o.image_ms.begin(), o.image_ms.end());
  pooling_ms.insert(pooling_ms.end(), o.pooling_ms.begin(), o.pooling_ms.end());
  cells_used += o.cells_used;
  cells_invalid += o.cells_invalid;
  cells_out_of_range += o.cells_out_of_range;
  max_memory_bytes = std::max(max_memory_bytes, o.max_memory_bytes);
  max_pooled_voxels = std::max(max_pooled_voxels, o.max_pooled_voxels);
  max_pooled_blocks = std::max(max_pooled_blocks, o.max_pooled_blocks);
}

nlohmann::json ImageFusionFigures::weightsJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t w = 0; w < combined.size(); ++w) {
    nlohmann::json e = Scores(combined[w]);
    e["weight"] = weights[w];
    out.push_back(e);
  }
  return out;
}

nlohmann::json ImageFusionFigures::statsJson(const ImageFusionSetup& setup) const {
  const double n = static_cast<double>(std::max<std::size_t>(1, target_voxels));
  return {{"image_model", setup.model_path},
          {"every_frames", setup.every},
          {"pooling", setup.mode == ViewPoolingMode::kMean ? "mean" : "max"},
          {"eps", kViewEvidenceEps},
          {"definition",
           "combined = normalised exp(log p3d + weight * log(pooled + eps)) of each target voxel "
           "(weight 0: the 3-D map's label); pooled = the voxel's image evidence, else that of its "
           "nearest neighbour ring within one voxel (view_pooling.h)"},
          {"images", image_ms.size()},
          {"ms_per_image_median", Quantile(image_ms, 0.5)},
          {"ms_per_image_mean", Mean(image_ms)},
          {"pooling_ms_per_view_median", Quantile(pooling_ms, 0.5)},
          {"pooling_ms_per_view_mean", Mean(pooling_ms)},
          {"cells_used", cells_used},
          {"cells_invalid", cells_invalid},
          {"cells_out_of_range", cells_out_of_range},
          {"memory_bytes_max", max_memory_bytes},
          {"pooled_voxels_max", max_pooled_voxels},
          {"pooled_blocks_max", max_pooled_blocks},
          {"target_voxels", target_voxels},
          {"covered_own_fraction", covered_own / n},
          {"covered_neighbour_fraction", covered_neighbour / n},
          {"image_only_on_covered", Scores(image_only)},
          {"three_d_on_covered", Scores(three_d_on_covered)}};
}

std::string ImageFusionFigures::summary() const {
  std::string out;
  char line[200];
  for (std::size_t w = 0; w < combined.size(); ++w) {
    std::snprintf(line, sizeof(line), "    weight %-5g accuracy %.4f, mIoU %.4f\n", weights[w],
                  combined[w].accuracy(), combined[w].meanIou());
    out += line;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, target_voxels));
  std::snprintf(line, sizeof(line),
                "    covered %.3f (own %.3f); on covered: image only %.4f, 3-D %.4f; %zu images, "
                "%.1f ms/image, pooling %.2f ms/view, %.1f MB max\n",
                (covered_own + covered_neighbour) / n, covered_own / n, image_only.accuracy(),
                three_d_on_covered.accuracy(), image_ms.size(), Quantile(image_ms, 0.5),
                Quantile(pooling_ms, 0.5), max_memory_bytes / 1e6);
  out += line;
  return out;
}

SceneImageFusion::SceneImageFusion(const ImageFusionSetup& setup, const fusion::TsdfConfig& tsdf)
    : setup_(setup), pooling_([&] {
        ViewPoolingConfig c = ViewPoolingConfig::ForVolume(tsdf);
        c.mode = setup.mode;
        return c;
      }()) {}

Status SceneImageFusion::addFrame(int i, const sim::RenderedFrame& frame,
                                  const PinholeCamera& camera, const Isometry3d& T_map_optical) {
  if (i % setup_.every != 0) return Status::Ok();
  const std::string where = "image frame " + std::to_string(i) + ": ";
  Stopwatch iw;
  if (setup_.oracle) {
    if (Status s = OracleProbabilities(frame, &prob_); !s.ok()) {
      return Status::Error(where + s.message());
    }
  } else if (Status s =
                 setup_.model->infer(frame.rgb.data(), frame.width_px, frame.height_px, &prob_);
             !s.ok()) {
    return Status::Error(where + s.message());
  }
  costs_.image_ms.push_back(iw.elapsedMs());
  Stopwatch pw;
  ViewStats st;
  if (Status s = pooling_.addView({frame.width_px, frame.height_px, frame.depth_m.data()}, camera,
                                  T_map_optical, prob_.data(), &st);
      !s.ok()) {
    return Status::Error(where + s.message());
  }
  costs_.pooling_ms.push_back(pw.elapsedMs());
  costs_.cells_used += st.cells_used;
  costs_.cells_invalid += st.cells_invalid;
  costs_.cells_out_of_range += st.cells_out_of_range;
  return Status::Ok();
}

void SceneImageFusion::score(const fusion::TsdfVolume& volume, const SemanticMap& map,
                             const GroundTruthLookup& lookup, ImageFusionFigures* figures) const {
  ImageFusionFigures f = costs_;
  f.weights = setup_.weights;
  f.combined.assign(setup_.weights.size(), ConfusionMatrix());
  f.max_memory_bytes = pooling_.memoryBytes();
  f.max_pooled_voxels = pooling_.numVoxels();
  f.max_pooled_blocks = pooling_.numBlocks();
  const int s = volume.config().block_size_voxels;
  std::uint8_t target_class[kBlockVoxels];
  std::uint16_t target_instance[kBlockVoxels];
  float pooled[kNumClasses], out[kNumClasses];
  for (const auto& kv : volume.blocks()) {
    if (TargetsForBlock(volume, *kv.second, lookup, target_class, target_instance) == 0) continue;
    const SemanticBlock* labels = map.findBlock(kv.first);
    std::size_t j = 0;  // walks labels->voxels (sorted), as AddMapConfusion does
    for (int i = 0; i < kBlockVoxels; ++i) {
      if (target_class[i] == kNoTargetClass) continue;
      const ClassId truth = target_class[i];
      ++f.target_voxels;
      bool labelled = false;
      if (labels) {
        while (j < labels->voxels.size() && labels->voxels[j] < i) ++j;
        labelled = j < labels->voxels.size() && labels->voxels[j] == i;
      }
      if (!labelled) {  // no 3-D distribution to combine: unlabeled, as in AddMapConfusion
        for (ConfusionMatrix& cm : f.combined) cm.add(truth, 0);
        continue;
      }
      const ClassId label3d = labels->label[j];
      const VoxelIndex v = kv.first * s + VoxelIndex(i % s, (i / s) % s, i / (s * s));
      int views = 0, ring = 0;
      const bool covered = pooling_.pooledNear(v, pooled, &views, &ring);
      if (covered) {
        ++(ring == 0 ? f.covered_own : f.covered_neighbour);
        f.image_only.add(truth, Argmax(pooled));
        f.three_d_on_covered.add(truth, label3d);
      }
      for (std::size_t w = 0; w < setup_.weights.size(); ++w) {
        if (setup_.weights[w] == 0.0 || !covered) {
          f.combined[w].add(truth, label3d);  // CombineViewEvidence is the identity here
          continue;
        }
        CombineViewEvidence(labels->probOf(j), pooled, views, setup_.weights[w], out);
        f.combined[w].add(truth, Argmax(out));
      }
    }
  }
  figures->merge(f);
}

}  // namespace asu::semantic
