// asu_scene_tool: generate, inspect, render and take ground truth from scenes without ROS.
//   generate --seed N --out FILE [--area M2] [--rooms N] [--min-area M2] [--max-area M2]
//            [--model-library DIR (Gazebo model folders)] [--model-library-classes FILE (class map)]
//            [--library-fraction F (0.5)]
//            [--house-style classic|varied (classic)]
//   info SCENE_OR_WORLD [--json OUT] [--class-map FILE]
//   render SCENE --pose x,y,yaw,pan --out DIR [--noise none|gaussian|kinect] [--noise-seed N]
//   ground-truth SCENE --out FILE.ply [--voxel-size M]
// SCENE is a .yaml scene, a .world/.sdf Gazebo world, or seed:N for a generated house.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "asu_core/timing.h"
#include "asu_sim/frame_io.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/model_library_loader.h"
#include "asu_sim/scene_io.h"
#include "asu_sim/scene_source.h"
#include "asu_sim/simulator.h"
#include "asu_sim/world_loader.h"

namespace {

using namespace asu;
using namespace asu::sim;

constexpr const char* kUsage =
    "usage: asu_scene_tool generate --seed N --out FILE.yaml [--area M2] [--rooms N] [--min-area M2] [--max-area M2]\n"
    "                                [--model-library DIR [--model-library-classes FILE]] [--library-fraction F]\n"
    "                                [--house-style classic|varied]\n"
    "       asu_scene_tool info SCENE [--json OUT] [--class-map FILE]\n"
    "       asu_scene_tool render SCENE --pose x,y,yaw,pan --out DIR [--noise MODEL] [--noise-seed N]\n"
    "       asu_scene_tool ground-truth SCENE --out FILE.ply [--voxel-size M]\n"
    "SCENE: a .yaml scene file, a Gazebo .world, or seed:N for a generated house.\n";

struct Args {
  std::string command, scene;
  std::map<std::string, std::string> options;
  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& fallback = "") const {
    auto it = options.find(k);
    return it == options.end() ? fallback : it->second;
  }
};

int Fail(const std::string& message) {
  std::cerr << "asu_scene_tool: " << message << "\n";
  return 1;
}

bool ParseArgs(int argc, char** argv, Args* args, std::string* error) {
  if (argc < 2) return false;
  args->command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      if (i + 1 >= argc) {
        *error = "option " + a + " needs a value";
        return false;
      }
      args->options[a.substr(2)] = argv[++i];
    } else if (args->scene.empty()) {
      args->scene = a;
    } else {
      *error = "unexpected argument '" + a + "'";
      return false;
    }
  }
  return true;
}

bool ParseNumber(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(*value);
}

Status LoadAnyScene(const Args& args, Scene* scene, std::vector<std::string>* report_out = nullptr) {
  SceneRequest request;
  request.class_map_path = args.get("class-map");
  if (args.scene.rfind("seed:", 0) == 0) {
    double seed = 0;
    if (!ParseNumber(args.scene.substr(5), &seed) || seed < 0 || seed > 4294967295.0) {
      return Status::Error("bad seed in '" + args.scene + "'");
    }
    request.seed = static_cast<std::uint32_t>(seed);
  } else {
    request.path = args.scene;
  }
  std::vector<std::string> report;
  const Status s = LoadSceneFromRequest(request, scene, &report);
  for (const std::string& line : report) std::cerr << line << "\n";
  if (report_out) *report_out = report;
  return s;
}

int Generate(const Args& args) {
  double seed = 0, area = 0;
  if (!ParseNumber(args.get("seed"), &seed) || seed < 0) return Fail("generate: --seed N (N >= 0) is required");
  if (!args.has("out")) return Fail("generate: --out FILE is required");
  if (args.has("area") && !ParseNumber(args.get("area"), &area)) return Fail("generate: --area must be a number");
  HouseConfig config;
  config.target_floor_area_m2 = area;
  double rooms = 0;
  if (args.has("rooms")) {
    if (!ParseNumber(args.get("rooms"), &rooms) || rooms < 1) return Fail("generate: --rooms must be a number >= 1");
    config.min_rooms = config.max_rooms = static_cast<int>(rooms);
  }
  if (args.has("min-area") && !ParseNumber(args.get("min-area"), &config.min_floor_area_m2)) {
    return Fail("generate: --min-area must be a number");
  }
  if (args.has("max-area") && !ParseNumber(args.get("max-area"), &config.max_floor_area_m2)) {
    return Fail("generate: --max-area must be a number");
  }
  if (args.has("house-style") && !HouseStyleFromName(args.get("house-style"), &config.style)) {
    return Fail("generate: --house-style must be classic or varied");
  }
  if (args.has("library-fraction") &&
      !ParseNumber(args.get("library-fraction"), &config.library_fraction)) {
    return Fail("generate: --library-fraction must be a number");
  }
  if (args.has("model-library")) {
    auto library = std::make_shared<ModelLibrary>();
    std::vector<std::string> warnings;
    ModelLibraryOptions library_options;
    library_options.class_map_path = args.get("model-library-classes");  // empty: built-in map
    if (Status s = LoadModelLibrary(args.get("model-library"), library_options, library.get(), &warnings);
        !s.ok()) {
      return Fail(s.message());
    }
    for (const std::string& w : warnings) std::cerr << "model library: " << w << "\n";
    std::size_t triangles = 0;
    for (const LibraryModel& m : library->models) triangles += m.triangles;
    std::fprintf(stderr, "model library %s: %zu models, %zu triangles after decimation\n",
                 args.get("model-library").c_str(), library->models.size(), triangles);
    config.model_library = std::move(library);
  }
  Scene scene;
  Stopwatch watch;
  if (Status s = GenerateHouse(config, static_cast<std::uint32_t>(seed), &scene); !s.ok()) return Fail(s.message());
  const double ms = watch.elapsedMs();
  if (config.model_library) {
    int pieces = 0;
    for (const SceneObject& o : scene.objects) pieces += o.name.find('/') != std::string::npos;
    std::printf("%d library pieces, %zu triangles in the house\n", pieces, SceneTriangles(scene).size());
  }
  if (Status s = SaveScene(scene, args.get("out")); !s.ok()) return Fail(s.message());
  std::printf("generated %s: %zu rooms, %.1f m2, %zu objects, %zu parts in %.1f ms -> %s\n", scene.name.c_str(),
              scene.rooms.size(), scene.floor_area_m2, scene.objects.size(), scene.numParts(), ms,
              args.get("out").c_str());
  return 0;
}

bool IsWorldPath(const std::string& path) {
  for (const char* suffix : {".world", ".sdf"}) {
    const std::string s = suffix;
    if (path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0) return true;
  }
  return false;
}

// A Gazebo world with its whole load report (LoadSceneFromRequest gives its lines, not the
// structured report). The report is printed to stderr whether or not the load succeeds.
Status LoadWorldWithReport(const Args& args, Scene* scene, WorldLoadReport* report,
                           std::vector<std::string>* lines) {
  const std::string map_path = args.has("class-map") ? args.get("class-map") : DefaultClassMapPath();
  ClassMap map;
  if (Status s = ClassMap::Load(map_path, &map); !s.ok()) return s;
  const Status s = LoadGazeboWorld(args.scene, map, WorldLoadOptions(), scene, report);
  if (s.ok()) {
    lines->push_back("loaded world " + args.scene + ": " + std::to_string(report->models_loaded) +
                     " models, " + std::to_string(report->parts_loaded) + " parts");
  }
  for (const std::string& f : report->fallbacks) lines->push_back("fallback: " + f);
  for (const std::string& k : report->skipped) lines->push_back("skipped: " + k);
  for (const std::string& w : report->warnings) lines->push_back("warning: " + w);
  for (const std::string& line : *lines) std::cerr << line << "\n";
  return s;
}

void PrintList(const char* title, const std::vector<std::string>& lines) {
  std::printf("  %s: %zu\n", title, lines.size());
  for (const std::string& line : lines) std::printf("    %s\n", line.c_str());
}

int Info(const Args& args) {
  Scene scene;
  std::vector<std::string> report;
  WorldLoadReport world_report;
  if (IsWorldPath(args.scene)) {
    if (Status s = LoadWorldWithReport(args, &scene, &world_report, &report); !s.ok()) {
      return Fail(s.message());
    }
  } else {
    if (Status s = LoadAnyScene(args, &scene, &report); !s.ok()) return Fail(s.message());
    world_report.skipped = scene.skipped;  // what a scene file's loader left out, if anything
  }
  std::map<std::string, int> classes;
  for (const SceneObject& o : scene.objects) ++classes[ClassName(o.class_id)];
  const Eigen::AlignedBox3d b = scene.bounds();
  nlohmann::json j;
  j["name"] = scene.name;
  j["source"] = scene.source;
  j["objects"] = scene.objects.size();
  j["parts"] = scene.numParts();
  j["triangles"] = SceneTriangles(scene).size();
  j["classes"] = classes;
  j["area_m2"] = scene.floor_area_m2;
  j["rooms"] = scene.rooms.size();
  j["skipped"] = world_report.skipped;      // not loaded: "what: why"
  j["warnings"] = world_report.warnings;    // loaded, but worth a look
  j["fallbacks"] = world_report.fallbacks;  // visual meshes replaced by collision geometry
  j["loaded"] = world_report.loaded;        // "model -> class (parts)", worlds only
  j["load_report"] = report;  // the lines above as printed to stderr while loading
  j["bounds_min_m"] = {b.min().x(), b.min().y(), b.min().z()};
  j["bounds_max_m"] = {b.max().x(), b.max().y(), b.max().z()};
  j["start_pose"] = {{"x_m", scene.start_pose.x_m}, {"y_m", scene.start_pose.y_m}, {"yaw_rad", scene.start_pose.yaw_rad}};
  std::printf("%s (%s)\n  %zu objects, %zu parts, %zu rooms, %.1f m2 of floor\n", scene.name.c_str(),
              scene.source.c_str(), scene.objects.size(), scene.numParts(), scene.rooms.size(), scene.floor_area_m2);
  for (const auto& [name, count] : classes) std::printf("  %-16s %d\n", name.c_str(), count);
  PrintList("skipped", world_report.skipped);
  PrintList("warnings", world_report.warnings);
  if (!world_report.fallbacks.empty()) PrintList("fallbacks", world_report.fallbacks);
  if (args.has("json")) {
    std::ofstream out(args.get("json"));
    out << j.dump(2) << "\n";
    if (!out) return Fail(args.get("json") + ": cannot write");
  }
  return 0;
}

int Render(const Args& args) {
  if (!args.has("pose") || !args.has("out")) return Fail("render: --pose x,y,yaw,pan and --out DIR are required");
  std::vector<double> pose;
  std::stringstream ss(args.get("pose"));
  for (std::string item; std::getline(ss, item, ',');) {
    double v = 0;
    if (!ParseNumber(item, &v)) return Fail("render: --pose: '" + item + "' is not a number");
    pose.push_back(v);
  }
  if (pose.size() != 4) return Fail("render: --pose needs 4 values x,y,yaw,pan (m, m, rad, rad)");
  Scene scene;
  if (Status s = LoadAnyScene(args, &scene); !s.ok()) return Fail(s.message());
  SimulatorConfig config;
  if (args.has("noise") && !DepthNoiseModelFromName(args.get("noise"), &config.render.noise.model)) {
    return Fail("render: --noise must be none, gaussian or kinect");
  }
  double noise_seed = 1;
  if (args.has("noise-seed") && (!ParseNumber(args.get("noise-seed"), &noise_seed) || noise_seed < 0)) {
    return Fail("render: --noise-seed must be a non-negative number");
  }
  config.render.noise.seed = static_cast<std::uint64_t>(noise_seed);
  Renderer renderer(scene, config.render);
  const Isometry3d T_map_optical = IsometryFromPose2d({pose[0], pose[1], pose[2]}) *
                                   T_base_pan(config.robot, pose[3]) * T_pan_optical();
  RenderedFrame frame;
  renderer.render(T_map_optical, &frame);
  if (Status s = SaveFramePngs(frame, args.get("out")); !s.ok()) return Fail(s.message());
  std::printf("rendered %dx%d from (%.2f, %.2f, yaw %.2f, pan %.2f) -> %s/{rgb,depth,label,label_color,instance}.png\n",
              frame.width_px, frame.height_px, pose[0], pose[1], pose[2], pose[3], args.get("out").c_str());
  return 0;
}

int GroundTruth(const Args& args) {
  if (!args.has("out")) return Fail("ground-truth: --out FILE.ply is required");
  double voxel_size_m = kDefaultVoxelSizeM;
  if (args.has("voxel-size") && (!ParseNumber(args.get("voxel-size"), &voxel_size_m) || voxel_size_m < 0.005)) {
    return Fail("ground-truth: --voxel-size must be a number >= 0.005 (m)");
  }
  Scene scene;
  if (Status s = LoadAnyScene(args, &scene); !s.ok()) return Fail(s.message());
  const GroundTruthGrid grid = ComputeGroundTruth(scene, voxel_size_m);
  if (Status s = SaveGroundTruthPly(grid, args.get("out")); !s.ok()) return Fail(s.message());
  std::printf("wrote %zu surface voxels (%.3f m) -> %s\n", grid.voxels.size(), voxel_size_m, args.get("out").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") {
      std::cout << kUsage;
      return 0;
    }
  }
  Args args;
  std::string error;
  if (!ParseArgs(argc, argv, &args, &error)) {
    if (!error.empty()) std::cerr << "asu_scene_tool: " << error << "\n";
    std::cerr << kUsage;
    return 2;
  }
  if (args.command == "generate") return Generate(args);
  if (args.command != "info" && args.command != "render" && args.command != "ground-truth") {
    std::cerr << "asu_scene_tool: unknown command '" << args.command << "'\n" << kUsage;
    return 2;
  }
  if (args.scene.empty()) {
    std::cerr << "asu_scene_tool: " << args.command << " needs a SCENE\n" << kUsage;
    return 2;
  }
  if (args.command == "info") return Info(args);
  if (args.command == "render") return Render(args);
  return GroundTruth(args);
}
