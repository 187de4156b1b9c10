// asu_semantic_dataset: writes the semantic network's training data (see
// asu_semantic/eval/dataset_export.h for the files): per seed, a generated house surveyed with the
// noisy simulated Kinect, fused into a TSDF volume, and exported at several frame counts with the
// ground-truth targets of its surface voxels. Resumable: existing snapshots are skipped.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "asu_core/timing.h"
#include "asu_semantic/eval/dataset_export.h"

namespace {

using asu::semantic::DatasetExportConfig;

constexpr char kUsage[] =
    "usage: asu_semantic_dataset --seeds A-B[,C-D,E,...] --split NAME --out DIR\n"
    "                            [--frames 900] [--snapshots F1,F2,...]\n"
    "                            [--area-min-m2 60] [--area-max-m2 250] [--step-m 0.1]\n"
    "                            [--clearance-m 0.15]\n"
    "  Writes DIR/NAME/s<seed>_f<F>/{blocks,tsdf,rgb,target,instance}.npy + meta.json for\n"
    "  every seed (ranges inclusive) and snapshot frame count F (ascending, <= frames; default\n"
    "  frames/6, frames/3, 2*frames/3, frames, i.e. 150,300,600,900). The target floor area of\n"
    "  a seed's house is drawn from the seed, uniform in [area-min-m2, area-max-m2]. Snapshots\n"
    "  whose meta.json exists are skipped. --step-m and --clearance-m set the survey trajectory\n"
    "  (distance between frames; margin kept from obstacles beyond the robot radius, small\n"
    "  enough for the survey to pass doorways). Exit 0 ok, 1 a seed failed, 2 bad arguments.\n";

int BadArgument(const std::string& name, const std::string& why) {
  std::cerr << "asu_semantic_dataset: " << name << ": " << why << "\n" << kUsage;
  return 2;
}

bool ParseUint(const std::string& text, unsigned long long max, unsigned long long* value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  *value = std::strtoull(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0' && *value <= max;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

// "A-B,C,D-E" -> the seeds in order; false on a malformed item or a reversed range.
bool ParseSeeds(const std::string& text, std::vector<std::uint32_t>* seeds) {
  for (const std::string& item : SplitComma(text)) {
    const std::size_t dash = item.find('-');
    unsigned long long a = 0, b = 0;
    if (!ParseUint(item.substr(0, dash), 0xffffffffull, &a)) return false;
    b = a;
    if (dash != std::string::npos && !ParseUint(item.substr(dash + 1), 0xffffffffull, &b)) {
      return false;
    }
    if (b < a || b - a > 10000000ull) return false;
    for (unsigned long long s = a; s <= b; ++s) seeds->push_back(static_cast<std::uint32_t>(s));
  }
  return !seeds->empty();
}

bool ParseFrameList(const std::string& text, std::vector<int>* frames) {
  for (const std::string& item : SplitComma(text)) {
    unsigned long long f = 0;
    if (!ParseUint(item, 100000000ull, &f)) return false;
    frames->push_back(static_cast<int>(f));
  }
  return true;
}

// The option that sets a DatasetExportConfig field (validate() names the field).
std::string OptionOfField(const std::string& field) {
  if (field == "out_dir") return "--out";
  if (field == "snapshot_frames") return "--snapshots";
  if (field == "survey_clearance_m") return "--clearance-m";
  std::string option = "--" + field;
  for (char& c : option) c = c == '_' ? '-' : c;
  return option;
}

std::vector<int> DefaultSnapshots(int frames) {
  std::vector<int> snapshots;
  for (int f : {frames / 6, frames / 3, 2 * frames / 3, frames}) {
    if (f >= 1 && (snapshots.empty() || f > snapshots.back())) snapshots.push_back(f);
  }
  return snapshots;
}

}  // namespace

int main(int argc, char** argv) {
  DatasetExportConfig config;
  std::vector<std::uint32_t> seeds;
  bool have_snapshots = false;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--help" || key == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc)
      return BadArgument(key, key.rfind("--", 0) == 0 ? "needs a value" : "unknown argument");
    const std::string value = argv[++i];
    unsigned long long n = 0;
    if (key == "--seeds") {
      if (!ParseSeeds(value, &seeds))
        return BadArgument(key, "expected A-B[,C-D,E,...], got '" + value + "'");
    } else if (key == "--split") {
      config.split = value;
    } else if (key == "--out") {
      config.out_dir = value;
    } else if (key == "--frames") {
      if (!ParseUint(value, 100000000ull, &n) || n < 1)
        return BadArgument(key, "expected a positive integer, got '" + value + "'");
      config.frames = static_cast<int>(n);
    } else if (key == "--snapshots") {
      config.snapshot_frames.clear();
      if (!ParseFrameList(value, &config.snapshot_frames))
        return BadArgument(key, "expected F1,F2,..., got '" + value + "'");
      have_snapshots = true;
    } else if (key == "--area-min-m2") {
      if (!ParseDouble(value, &config.area_min_m2))
        return BadArgument(key, "expected a number, got '" + value + "'");
    } else if (key == "--area-max-m2") {
      if (!ParseDouble(value, &config.area_max_m2))
        return BadArgument(key, "expected a number, got '" + value + "'");
    } else if (key == "--step-m") {
      if (!ParseDouble(value, &config.step_m))
        return BadArgument(key, "expected a number, got '" + value + "'");
    } else if (key == "--clearance-m") {
      if (!ParseDouble(value, &config.survey_clearance_m))
        return BadArgument(key, "expected a number, got '" + value + "'");
    } else {
      return BadArgument(key, "unknown argument");
    }
  }
  if (seeds.empty()) return BadArgument("--seeds", "required");
  if (config.out_dir.empty()) return BadArgument("--out", "required");
  if (config.split.empty()) return BadArgument("--split", "required");
  if (!have_snapshots) config.snapshot_frames = DefaultSnapshots(config.frames);
  if (asu::Status s = config.validate(); !s.ok()) {
    return BadArgument(OptionOfField(s.message().substr(0, s.message().find(':'))), s.message());
  }

  asu::Stopwatch total;
  std::size_t written = 0, skipped = 0;
  for (std::uint32_t seed : seeds) {
    asu::semantic::SceneExportSummary summary;
    if (asu::Status s = asu::semantic::ExportSceneSnapshots(config, seed, &summary); !s.ok()) {
      std::cerr << "asu_semantic_dataset: " << s.message() << "\n";
      return 1;
    }
    written += summary.snapshots_written;
    skipped += summary.snapshots_skipped;
    if (summary.snapshots_written == 0) {
      std::printf("seed %u: all %d snapshots exist already\n", seed, summary.snapshots_skipped);
      std::fflush(stdout);
      continue;
    }
    std::printf(
        "seed %u: area %.1f m2 (target %.1f), %d frames, %zu blocks, %zu target voxels, "
        "%d snapshots written, %d skipped, %.1f s (scene %.1f, render %.1f, integrate %.1f, "
        "write %.1f)\n",
        seed, summary.floor_area_m2, summary.target_floor_area_m2, summary.frames_integrated,
        summary.last.num_blocks, summary.last.target_voxels, summary.snapshots_written,
        summary.snapshots_skipped, summary.seconds, summary.scene_seconds, summary.render_seconds,
        summary.integrate_seconds, summary.write_seconds);
    std::fflush(stdout);
  }
  std::printf("done: %zu seeds, %zu snapshots written, %zu skipped, %.1f s, in %s/%s\n",
              seeds.size(), written, skipped, total.elapsedMs() / 1000.0, config.out_dir.c_str(),
              config.split.c_str());
  return 0;
}
