// asu_semantic_object_sweep: chooses the object tracker's filter (min_voxels, min_confidence) on
// the VALIDATION houses (training/splits.json "val"; the benchmark's test houses are never used),
// scanned and labelled like the benchmark does, and prints object precision and recall for each
// setting (GT: the observed instances, bench_map_eval.h).
//   asu_semantic_object_sweep [--seeds 2000-2003] [--frames 1500] [--model PATH] [--json FILE]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_eval/bench_map_eval.h"
#include "asu_eval/bench_options.h"
#include "asu_eval/bench_scene.h"
#include "asu_sim/ground_truth.h"

namespace {

using namespace asu;
using namespace asu::semantic;

bool ParseSeeds(const std::string& text, std::vector<std::uint32_t>* seeds) {
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string part = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const std::size_t dash = part.find('-');
    try {
      const long a = std::stol(part.substr(0, dash));
      const long b = dash == std::string::npos ? a : std::stol(part.substr(dash + 1));
      if (a < 0 || b < a) return false;
      for (long s = a; s <= b; ++s) seeds->push_back(static_cast<std::uint32_t>(s));
    } catch (const std::exception&) {
      return false;
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return !seeds->empty();
}

}  // namespace

int main(int argc, char** argv) {
  std::string seeds_text = "2000-2003", model_path = std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_v1.onnx";
  std::string json_path;
  int frames = 1500;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << "usage: asu_semantic_object_sweep [--seeds 2000-2003] [--frames 1500] "
                   "[--model PATH] [--json FILE]\n";
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << key << ": missing value\n";
      return 2;
    }
    const std::string value = argv[++i];
    if (key == "--seeds") seeds_text = value;
    else if (key == "--frames") frames = std::atoi(value.c_str());
    else if (key == "--model") model_path = value;
    else if (key == "--json") json_path = value;
    else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  std::vector<std::uint32_t> seeds;
  if (!ParseSeeds(seeds_text, &seeds) || frames < 1) {
    std::cerr << "--seeds or --frames: invalid\n";
    return 2;
  }
  SemanticModelConfig mc;
  mc.path = model_path;
  mc.num_threads = 2;
  std::unique_ptr<SemanticModel> loaded;
  if (Status s = SemanticModel::Load(mc, &loaded); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 1;
  }
  std::shared_ptr<SemanticModel> model(std::move(loaded));
  const std::vector<int> min_voxels = {40, 60, 80, 120, 160};
  const std::vector<float> min_confidence = {0.0f, 0.5f, 0.6f, 0.7f, 0.8f};
  std::vector<ObjectCounts> totals(min_voxels.size() * min_confidence.size());
  for (std::uint32_t seed : seeds) {
    DatasetExportConfig config;
    config.frames = frames;
    config.snapshot_frames = {frames};
    BenchScene bs;
    if (Status s = MakeHouseBenchScene(config, seed, &bs); !s.ok()) {
      std::cerr << s.message() << "\n";
      return 1;
    }
    fusion::TsdfVolume volume{fusion::TsdfConfig()};
    if (Status s = FuseWholeSurvey(bs, &volume); !s.ok()) {
      std::cerr << "seed " << seed << ": " << s.message() << "\n";
      return 1;
    }
    SemanticMap map(model, SemanticMapConfig());
    map.markAll(volume);
    if (Status s = map.update(volume, nullptr); !s.ok()) {
      std::cerr << s.message() << "\n";
      return 1;
    }
    const sim::GroundTruthGrid gt = sim::ComputeGroundTruth(bs.scene, volume.config().voxel_size_m);
    const GroundTruthLookup lookup(gt);
    ConfusionMatrix cm;
    std::vector<ObservedTarget> targets;
    AddMapConfusion(volume, map, lookup, &cm, &targets);
    for (std::size_t a = 0; a < min_voxels.size(); ++a)
      for (std::size_t b = 0; b < min_confidence.size(); ++b) {
        ObjectTrackerConfig tc;
        tc.min_voxels = min_voxels[a];
        tc.min_confidence = min_confidence[b];
        ObjectScores scores;
        if (Status s = ScoreObjects(map, targets, gt, 0.25, tc, &scores); !s.ok()) {
          std::cerr << s.message() << "\n";
          return 1;
        }
        ObjectCounts& t = totals[a * min_confidence.size() + b];
        t.predicted += scores.matched.predicted;
        t.ground_truth += scores.matched.ground_truth;
        t.true_positives += scores.matched.true_positives;
      }
    std::printf("seed %u: accuracy %.3f\n", seed, cm.accuracy());
    std::fflush(stdout);
  }
  nlohmann::json j = nlohmann::json::array();
  std::printf("min_voxels min_confidence  precision recall  (predicted / ground truth / matched)\n");
  for (std::size_t a = 0; a < min_voxels.size(); ++a)
    for (std::size_t b = 0; b < min_confidence.size(); ++b) {
      const ObjectCounts& t = totals[a * min_confidence.size() + b];
      const double p = t.predicted ? double(t.true_positives) / t.predicted : 1.0;
      const double r = t.ground_truth ? double(t.true_positives) / t.ground_truth : 1.0;
      std::printf("%10d %14.2f  %9.3f %6.3f  (%d / %d / %d)\n", min_voxels[a], min_confidence[b], p,
                  r, t.predicted, t.ground_truth, t.true_positives);
      j.push_back({{"min_voxels", min_voxels[a]}, {"min_confidence", min_confidence[b]},
                   {"precision", p}, {"recall", r}, {"predicted", t.predicted},
                   {"ground_truth", t.ground_truth}, {"true_positives", t.true_positives}});
    }
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(1) << "\n";
  return 0;
}
