#include "asu_bench/bench_options.h"

#include <cmath>
#include <filesystem>
#include <iterator>
#include <sstream>

namespace asu::bench {

namespace fs = std::filesystem;

namespace {

struct MethodEntry {
  Method method;
  const char* name;
};
constexpr MethodEntry kMethods[] = {
    {Method::kOurs, "ours"},
    {Method::kOccupancyOnly, "occupancy_only"},
    {Method::kSemanticOnly, "semantic_only"},
    {Method::kNearestFrontier, "nearest_frontier"},
    {Method::kDijkstra, "dijkstra"},
    {Method::kFixedForward, "fixed_forward"},
};
// Named in --methods only (after the others in report order).
constexpr MethodEntry kOptInMethods[] = {
    {Method::kOursTour, "ours_tour"},
};

Status ParseNumber(const std::string& option, const std::string& text, double* out) {
  try {
    std::size_t used = 0;
    *out = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*out)) return Status::Ok();
  } catch (const std::exception&) {
  }
  return Status::Error(option + ": '" + text + "' is not a number");
}

Status ParseInt(const std::string& option, const std::string& text, long long* out) {
  try {
    std::size_t used = 0;
    *out = std::stoll(text, &used);
    if (used == text.size()) return Status::Ok();
  } catch (const std::exception&) {
  }
  return Status::Error(option + ": '" + text + "' is not an integer");
}

Status ParseMethods(const std::string& text, std::vector<Method>* out) {
  out->clear();
  std::stringstream ss(text);
  std::string name;
  while (std::getline(ss, name, ',')) {
    Method m;
    if (!MethodFromName(name, &m)) {
      return Status::Error("--methods: unknown method '" + name + "' (known: ours, occupancy_only,"
                           " semantic_only, nearest_frontier, dijkstra, fixed_forward, ours_tour)");
    }
    for (Method seen : *out) {
      if (seen == m) return Status::Error("--methods: '" + name + "' given twice");
    }
    out->push_back(m);
  }
  if (out->empty()) return Status::Error("--methods: empty list");
  // Report order, whatever the order given.
  std::vector<Method> ordered, order = AllMethods();
  for (const MethodEntry& e : kOptInMethods) order.push_back(e.method);
  for (Method m : order) {
    for (Method given : *out) {
      if (given == m) ordered.push_back(m);
    }
  }
  *out = ordered;
  return Status::Ok();
}

Status ParseShard(const std::string& text, int* index, int* count) {
  const std::size_t slash = text.find('/');
  long long i = 0, n = 0;
  if (slash == std::string::npos || !ParseInt("--shard", text.substr(0, slash), &i).ok() ||
      !ParseInt("--shard", text.substr(slash + 1), &n).ok() || n < 1 || i < 1 || i > n ||
      n > 100000) {
    return Status::Error("--shard: '" + text + "' is not i/n with 1 <= i <= n");
  }
  *index = static_cast<int>(i);
  *count = static_cast<int>(n);
  return Status::Ok();
}

}  // namespace

const std::vector<Method>& AllMethods() {
  static const std::vector<Method> all = [] {
    std::vector<Method> v;
    for (const MethodEntry& e : kMethods) v.push_back(e.method);
    return v;
  }();
  return all;
}

const char* MethodName(Method m) {
  for (const MethodEntry& e : kMethods) {
    if (e.method == m) return e.name;
  }
  for (const MethodEntry& e : kOptInMethods) {
    if (e.method == m) return e.name;
  }
  return "unknown";
}

bool MethodFromName(const std::string& name, Method* m) {
  for (const MethodEntry& e : kMethods) {
    if (name == e.name) {
      *m = e.method;
      return true;
    }
  }
  for (const MethodEntry& e : kOptInMethods) {
    if (name == e.name) {
      *m = e.method;
      return true;
    }
  }
  return false;
}

planner::ExplorationConfig PlannerConfigFor(Method m, const planner::ExplorationConfig& ours) {
  planner::ExplorationConfig c = ours;
  switch (m) {
    case Method::kOurs:
      break;
    case Method::kOccupancyOnly:
      c.objective = planner::Objective::kOccupancyOnly;
      break;
    case Method::kSemanticOnly:
      c.objective = planner::Objective::kSemanticOnly;
      break;
    case Method::kNearestFrontier:
      c.objective = planner::Objective::kNearestFrontier;
      break;
    case Method::kDijkstra:
      c.lattice.path_mode = planner::PathMode::kDijkstra;
      break;
    case Method::kFixedForward:
      c.lattice.camera_mode = planner::CameraMode::kFixedForward;
      break;
    case Method::kOursTour:
      c.nbv_strategy = planner::NbvPolicy::kTour;
      break;
  }
  return c;
}

std::string RunSpec::id() const { return scene.id + "__" + MethodName(method); }

Status BenchOptions::validate() const {
  if (scenes < 0 || scenes > 10000) return Status::Error("--scenes must be in [0, 10000]");
  if (!(min_area_m2 > 0.0 && min_area_m2 <= max_area_m2)) {
    return Status::Error("--min-area and --max-area must satisfy 0 < min <= max");
  }
  if (methods.empty()) return Status::Error("--methods: empty list");
  if (!(max_sim_time_s > 0.0 && max_sim_time_s <= 86400.0)) {
    return Status::Error("--max-sim-time must be in (0, 86400] s");
  }
  if (!(sample_period_s >= 0.1 && sample_period_s <= max_sim_time_s)) {
    return Status::Error("--sample-period must be in [0.1 s, --max-sim-time]");
  }
  if (!(camera_rate_hz > 0.0 && camera_rate_hz <= 100.0)) {
    return Status::Error("--camera-rate must be in (0, 100] Hz");
  }
  if (!(semantic_period_s > 0.0 && semantic_period_s <= 60.0)) {
    return Status::Error("--semantic-period must be in (0, 60] s");
  }
  if (!(relabel_min_input_change >= 0.0 && relabel_min_input_change < 1.0)) {
    return Status::Error("--relabel-min-change must be in [0, 1)");
  }
  if (!(start_clearance_m >= 0.0 && start_clearance_m <= 5.0)) {
    return Status::Error("--start-clearance must be in [0, 5] m");
  }
  if (jobs < 1 || jobs > 256) return Status::Error("--jobs must be in [1, 256]");
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count) {
    return Status::Error("--shard must be i/n with 1 <= i <= n");
  }
  if (out_dir.empty()) return Status::Error("--out must not be empty");
  if (model_path.empty()) return Status::Error("--model must not be empty");
  for (const std::string& f : scene_files) {
    if (!std::filesystem::is_regular_file(f)) return Status::Error("--scene: no such file: " + f);
  }
  if (scenes == 0 && scene_files.empty() &&
      (default_world.empty() || !std::filesystem::is_regular_file(default_world))) {
    return Status::Error("--scenes 0 and no --scene: nothing to run");
  }
  return Status::Ok();
}

std::string BenchUsage() {
  return "usage: asu_bench [options]                      the sweep, then the report\n"
         "       asu_bench merge --out DIR SHARD_DIR...     one report from shards' folders\n"
         "scenes:\n"
         "  --scenes N            generated houses (default 20), seeds S .. S+N-1\n"
         "  --seed S              first house seed, also the noise seed of file scenes (1)\n"
         "  --min-area/--max-area floor area of the generated houses, m2 (100, 250)\n"
         "  --scene FILE          a scene file (.yaml) or Gazebo world (.world); repeatable\n"
         "  --no-default-world    leave out the bookstore of ../shared (run when present)\n"
         "runs:\n"
         "  --methods a,b,...     of ours, occupancy_only, semantic_only, nearest_frontier,\n"
         "                        dijkstra, fixed_forward (default all); also ours_tour\n"
         "                        (ours with the planner's nbv_strategy tour), named only\n"
         "  --max-sim-time S      a run ends when the planner is done or at S (1800)\n"
         "  --sample-period S     one metrics row per S simulated seconds (5)\n"
         "  --camera-rate HZ      RGB-D frames fused per simulated second (10)\n"
         "  --semantic-period S   semantic map update period (1)\n"
         "  --relabel-min-change X  the semantic map's change gate (0.1, the node's\n"
         "                        ~relabel_min_input_change; 0: every change re-labels)\n"
         "  --start-clearance M   the robot starts M from any obstacle (1)\n"
         "  --model FILE          the semantic network (the shipped semnet_v1.onnx)\n"
         "execution:\n"
         "  --out DIR             output folder (asu_bench_results); complete runs in it are\n"
         "                        not run again\n"
         "  --jobs N              runs in parallel, one process each (1)\n"
         "  --shard i/n           only runs k with k mod n = i-1 (spread a sweep over machines)\n"
         "  --no-report           runs only; no metrics.csv, summary.json, report.md, plots\n";
}

Status ParseBenchArgs(const std::vector<std::string>& args, BenchOptions* o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& k = args[i];
    if (k == "--no-default-world") {
      o->default_world.clear();
      continue;
    }
    if (k == "--no-report") {
      o->plots = false;
      continue;
    }
    static const char* kValued[] = {"--scenes", "--seed", "--min-area", "--max-area", "--scene",
                                    "--methods", "--max-sim-time", "--sample-period",
                                    "--camera-rate", "--semantic-period", "--start-clearance",
                                    "--relabel-min-change",
                                    "--model", "--out", "--jobs", "--run", "--shard"};
    bool known = false;
    for (const char* name : kValued) known |= k == name;
    if (!known) return Status::Error("unknown option '" + k + "'");
    if (i + 1 >= args.size()) return Status::Error(k + ": missing value");
    const std::string& v = args[++i];
    double d = 0.0;
    long long n = 0;
    Status s = Status::Ok();
    if (k == "--scenes") {
      if ((s = ParseInt(k, v, &n)).ok()) o->scenes = static_cast<int>(n);
    } else if (k == "--seed") {
      if ((s = ParseInt(k, v, &n)).ok()) {
        if (n < 0 || n > 0xFFFFFFFFLL) return Status::Error("--seed must be in [0, 2^32)");
        o->seed = static_cast<std::uint32_t>(n);
      }
    } else if (k == "--min-area") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->min_area_m2 = d;
    } else if (k == "--max-area") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->max_area_m2 = d;
    } else if (k == "--scene") {
      o->scene_files.push_back(v);
    } else if (k == "--methods") {
      s = ParseMethods(v, &o->methods);
    } else if (k == "--max-sim-time") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->max_sim_time_s = d;
    } else if (k == "--sample-period") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->sample_period_s = d;
    } else if (k == "--camera-rate") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->camera_rate_hz = d;
    } else if (k == "--semantic-period") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->semantic_period_s = d;
    } else if (k == "--relabel-min-change") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->relabel_min_input_change = d;
    } else if (k == "--start-clearance") {
      if ((s = ParseNumber(k, v, &d)).ok()) o->start_clearance_m = d;
    } else if (k == "--model") {
      o->model_path = v;
    } else if (k == "--out") {
      o->out_dir = v;
    } else if (k == "--jobs") {
      if ((s = ParseInt(k, v, &n)).ok()) o->jobs = static_cast<int>(std::min(n, 100000LL));
    } else if (k == "--run") {
      o->run_only = v;
    } else if (k == "--shard") {
      s = ParseShard(v, &o->shard_index, &o->shard_count);
    }
    if (!s.ok()) return s;
  }
  return o->validate();
}

std::vector<SceneSpec> SceneSet(const BenchOptions& o) {
  std::vector<SceneSpec> out;
  for (int k = 0; k < o.scenes; ++k) {
    SceneSpec s;
    s.seed = o.seed + static_cast<std::uint32_t>(k);
    s.id = "house_s" + std::to_string(s.seed);
    out.push_back(s);
  }
  std::vector<std::string> files = o.scene_files;
  if (!o.default_world.empty() && std::filesystem::is_regular_file(o.default_world)) {
    files.push_back(o.default_world);
  }
  for (const std::string& f : files) {
    SceneSpec s;
    s.generated = false;
    s.path = f;
    s.id = std::filesystem::path(f).stem().string();
    bool taken = false;
    for (const SceneSpec& other : out) taken |= other.id == s.id;
    if (taken) continue;  // the same file twice (or a file named like a house): run it once
    out.push_back(s);
  }
  return out;
}

std::vector<RunSpec> AllRuns(const BenchOptions& o) {
  std::vector<RunSpec> out;
  for (const SceneSpec& s : SceneSet(o)) {
    for (Method m : o.methods) out.push_back(RunSpec{s, m});
  }
  return out;
}

std::vector<RunSpec> ShardRuns(const BenchOptions& o) {
  std::vector<RunSpec> all = AllRuns(o), out;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard_count)) == o.shard_index - 1) {
      out.push_back(all[k]);
    }
  }
  return out;
}

nlohmann::json OptionsJson(const BenchOptions& o) {
  // Not the scene count, the files or the methods: they choose which runs a sweep has, not how a
  // run goes (a 2-scene sweep's runs are the first runs of the 20-scene one).
  return {{"seed", o.seed},
          {"min_area_m2", o.min_area_m2},
          {"max_area_m2", o.max_area_m2},
          {"max_sim_time_s", o.max_sim_time_s},
          {"sample_period_s", o.sample_period_s},
          {"camera_rate_hz", o.camera_rate_hz},
          {"semantic_period_s", o.semantic_period_s},
          {"relabel_min_input_change", o.relabel_min_input_change},
          {"start_clearance_m", o.start_clearance_m},
          {"model", std::filesystem::path(o.model_path).filename().string()}};
}

std::string PortablePath(const std::string& path, const std::string& repo_root) {
  fs::path root = fs::path(repo_root).lexically_normal();
  if (!root.empty() && !root.has_filename()) root = root.parent_path();  // a trailing slash
  const fs::path p(path);
  if (!p.is_absolute() || root.empty()) return path;
  const fs::path rel = p.lexically_normal().lexically_relative(root);
  if (rel.empty()) return path;
  auto first = rel.begin();
  // Inside the repository, or beside it (../shared): relative; anywhere else as given.
  const bool inside = *first != "..";
  const bool beside =
      !inside && std::distance(rel.begin(), rel.end()) > 1 && *std::next(first) != "..";
  return inside || beside ? rel.string() : path;
}

std::string PortableCommandLine(const std::vector<std::string>& args,
                                const std::string& repo_root) {
  std::string command = "asu_bench";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--run") {  // a worker's own addition
      ++i;
      continue;
    }
    command += " " + PortablePath(args[i], repo_root);
  }
  return command;
}

}  // namespace asu::bench
