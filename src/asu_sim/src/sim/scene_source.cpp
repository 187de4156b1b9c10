#include "asu_sim/scene_source.h"

#include <cstdlib>

#include "asu_sim/class_map.h"
#include "asu_sim/scene_io.h"
#include "asu_sim/world_loader.h"

#ifndef ASU_SIM_DEFAULT_CLASS_MAP
#define ASU_SIM_DEFAULT_CLASS_MAP ""
#endif

namespace asu::sim {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string DefaultClassMapPath() {
  if (const char* env = std::getenv("ASU_CLASS_MAP")) return env;
  return ASU_SIM_DEFAULT_CLASS_MAP;
}

Status LoadSceneFromRequest(const SceneRequest& request, Scene* scene,
                            std::vector<std::string>* report) {
  Scene loaded;
  if (request.path.empty()) {
    if (Status s = GenerateHouse(request.house, request.seed, &loaded); !s.ok()) {
      return Status::Error("house generator (seed " + std::to_string(request.seed) + "): " + s.message());
    }
    report->push_back("generated house seed " + std::to_string(request.seed) + ": " +
                      std::to_string(loaded.rooms.size()) + " rooms, " +
                      std::to_string(loaded.objects.size()) + " objects");
  } else if (EndsWith(request.path, ".world") || EndsWith(request.path, ".sdf")) {
    ClassMap map;
    const std::string map_path =
        request.class_map_path.empty() ? DefaultClassMapPath() : request.class_map_path;
    if (Status s = ClassMap::Load(map_path, &map); !s.ok()) return s;
    WorldLoadReport world_report;
    if (Status s = LoadGazeboWorld(request.path, map, WorldLoadOptions(), &loaded, &world_report);
        !s.ok()) {
      return s;
    }
    report->push_back("loaded world " + request.path + ": " + std::to_string(world_report.models_loaded) +
                      " models, " + std::to_string(world_report.parts_loaded) + " parts");
    for (const std::string& f : world_report.fallbacks) report->push_back("fallback: " + f);
    for (const std::string& s : world_report.skipped) report->push_back("skipped: " + s);
    for (const std::string& w : world_report.warnings) report->push_back("warning: " + w);
  } else if (EndsWith(request.path, ".yaml") || EndsWith(request.path, ".yml")) {
    if (Status s = LoadScene(request.path, &loaded); !s.ok()) return s;
    report->push_back("loaded scene " + request.path + ": " + std::to_string(loaded.objects.size()) + " objects");
  } else {
    return Status::Error(request.path + ": unknown scene type (expected .yaml, .yml, .world or .sdf)");
  }
  if (loaded.objects.empty()) return Status::Error(request.path + ": the scene has no objects");
  *scene = std::move(loaded);
  return Status::Ok();
}

}  // namespace asu::sim
