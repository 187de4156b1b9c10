#include "asu_eval/bench_figures.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace asu::semantic {

const char kObservedObjectsDefinition[] =
    "instances of the observed target voxels (TargetsForBlock on the final volume: surface voxels "
    "with ground truth at or next to them, with their instance ids) of object classes with at "
    "least 40 observed voxels, the box spanning those voxels; predicted = ObjectTracker "
    "(TunedObjectTrackerConfig: >= 120 voxels, mean confidence >= 0.7) on every labelled voxel "
    "of the final map; matched one-to-one by box IoU >= 0.25 within a class";

std::string WindowDefinition(const WindowConfig& c) {
  const std::string l = std::to_string(c.length_blocks), w = std::to_string(c.width_blocks);
  return "A = the final volume's blocks in a box " + l + " blocks long in x, " + w +
         " blocks wide in y, spanning the volume's z extent, at a seeded random position, |A| "
         "and |B| >= " +
         std::to_string(c.min_blocks) + " TSDF blocks, up to " +
         std::to_string(c.pairs_per_volume) +
         " pairs per house and overlap; B = A's box shifted along +x by round((1 - overlap) * " +
         l +
         ") blocks; stored record = SemanticMap fully computed on volume A; incremental = "
         "markChanged(B \\ A) + update on volume A u B; full = a fresh map, markAll + update on "
         "volume B alone; speedup = sum of full times / sum of incremental times (update "
         "total_ms); max abs diff = incremental map vs a fresh markAll on A u B, every block";
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

void BenchFigures::addWindow(int o, const WindowComparison& c) {
  Windows& w = windows[o];
  w.full_ms += c.full_ms;
  w.incremental_ms += c.incremental_ms;
  w.blocks_b.push_back(static_cast<double>(c.blocks_b));
  w.blocks_new.push_back(static_cast<double>(c.blocks_new));
  w.recomputed.push_back(static_cast<double>(c.recomputed_incremental));
  w.recomputed_full.push_back(static_cast<double>(c.recomputed_full));
  max_abs_diff = std::max(max_abs_diff, c.max_abs_diff);
  windows_same_layout = windows_same_layout && c.same_layout;
}

namespace {

nlohmann::json OrNull(bool valid, double value) {
  return valid && std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json ClassIouJson(const ConfusionMatrix& cm) {
  nlohmann::json j = nlohmann::json::object();
  for (ClassId c = 0; c < kNumClasses; ++c) {
    const double iou = cm.iou(c);
    j[ClassName(c)] = OrNull(iou >= 0.0, iou);
  }
  return j;
}

nlohmann::json BenchFigures::toJson(const WindowConfig& window_config, int opencv_threads) const {
  nlohmann::json j;
  j["semantic_ms_per_frame"] = Quantile(update_ms_per_frame, 0.5);
  j["semantic_update_ms_median"] = Quantile(update_ms, 0.5);
  j["semantic_update_ms_p95"] = Quantile(update_ms, 0.95);
  j["semantic_blocks_per_update_mean"] = Mean(update_blocks);
  j["semantic_updates"] = update_ms.size();
  j["online_voxel_accuracy"] = online.accuracy();
  j["online_mean_iou"] = online.meanIou();
  j["online_target_voxels"] = online.total();
  j["online_scoring"] =
      "after every update, the current map against the targets of the current volume, pooled "
      "over all updates and houses (a voxel counts once per update)";
  j["online_scoring_exact"] = online_scoring_exact;
  j["voxel_accuracy"] = final_cm.accuracy();
  j["mean_iou"] = final_cm.meanIou();
  j["class_iou"] = ClassIouJson(final_cm);
  j["target_voxels"] = final_cm.total();
  j["object_recall"] = ObjectRecall(objects);
  j["object_precision"] = ObjectPrecision(objects);
  j["objects_predicted"] = objects.predicted;
  j["objects_ground_truth"] = objects.ground_truth;
  j["objects_matched"] = objects.true_positives;
  j["object_gt"] = kObservedObjectsDefinition;
  j["object_iou_threshold"] = kObjectMatchIou;
  j["objects_identified"] = identified;
  j["objects_total"] = identified_total;
  j["objects_identified_definition"] =
      "CountIdentifiedObjects: ground-truth objects of the whole house (>= 40 voxels) with at "
      "least half of their voxels labelled with their class in the final map";
  int pairs = 0;
  for (int o = 0; o < 2; ++o) {
    const Windows& w = windows[o];
    const std::string n = std::to_string(static_cast<int>(std::lround(100 * kWindowOverlaps[o])));
    j["incremental_speedup_" + n] = OrNull(w.incremental_ms > 0.0, w.full_ms / w.incremental_ms);
    j["incremental_windows_" + n] = w.blocks_b.size();
    j["incremental_mean_blocks_b_" + n] = Mean(w.blocks_b);
    j["incremental_mean_blocks_new_" + n] = Mean(w.blocks_new);
    j["incremental_mean_recomputed_" + n] = Mean(w.recomputed);
    j["incremental_mean_recomputed_full_" + n] = Mean(w.recomputed_full);
    j["incremental_ms_total_" + n] = w.incremental_ms;
    j["incremental_full_ms_total_" + n] = w.full_ms;
    pairs += static_cast<int>(w.blocks_b.size());
  }
  j["incremental_max_abs_diff"] = OrNull(pairs > 0 && windows_same_layout, max_abs_diff);
  j["incremental_same_layout"] = windows_same_layout;
  j["incremental_window"] = WindowDefinition(window_config);
  j["opencv_threads"] = opencv_threads;
  j["opencv_threads_note"] =
      "online and incremental timings with opencv_threads OpenCV threads (the node's default); "
      "the OpenCV / onnxruntime comparison with 1 thread each";
  return j;
}

}  // namespace asu::semantic
