// The figures of the semantic benchmark (asu_semantic_bench), pooled over the test houses, and
// their JSON: the keys of issue #4 plus the counts and definitions behind them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_eval/bench_windows.h"
#include "asu_eval/confusion_matrix.h"
#include "asu_eval/object_eval.h"

namespace asu::semantic {

// The ground-truth objects of object_recall / object_precision (see bench_map_eval.h:
// ObservedGroundTruthObjects), as written into the JSON.
extern const char kObservedObjectsDefinition[];
constexpr double kObjectMatchIou = 0.25;
constexpr double kWindowOverlaps[2] = {0.5, 0.75};

// The window pairs of bench_windows.h for this config, in words.
std::string WindowDefinition(const WindowConfig& config);

// The element at rank floor(q * n) of the sorted values (q = 0.5: the median); 0 when empty.
double Quantile(std::vector<double> values, double q);
double Mean(const std::vector<double>& values);

// {class name: IoU} over the whole catalog; null where the class is neither true nor predicted.
nlohmann::json ClassIouJson(const ConfusionMatrix& cm);

struct BenchFigures {
  // Online: one entry per SemanticMap::update.
  std::vector<double> update_ms, update_ms_per_frame, update_blocks;
  ConfusionMatrix online;  // the current map after every update, pooled
  bool online_scoring_exact = true;
  // Fully scanned.
  ConfusionMatrix final_cm;
  ObjectCounts objects;  // matched against the observed ground-truth objects
  int identified = 0, identified_total = 0;
  // Incremental against full, per overlap (kWindowOverlaps).
  struct Windows {
    double full_ms = 0.0, incremental_ms = 0.0;
    std::vector<double> blocks_b, blocks_new, recomputed, recomputed_full;
  } windows[2];
  double max_abs_diff = 0.0;
  bool windows_same_layout = true;

  void addWindow(int overlap_index, const WindowComparison& c);
  // Every pooled figure; opencv_threads = the threads of the timed online and window parts.
  nlohmann::json toJson(const WindowConfig& window_config, int opencv_threads) const;
};

}  // namespace asu::semantic
