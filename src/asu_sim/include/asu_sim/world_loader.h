// Gazebo world import: an SDF .world (sdformat 12) with <include>d model:// models, static
// <box>, <cylinder>, <sphere> and <mesh> geometry (meshes read by Assimp: Collada, OBJ, STL),
// poses composed (world <- model <- link <- visual). Each model gets its class from its name
// through a ClassMap. Visual geometry is used; when a visual mesh file is missing, the
// collision geometry of the same link is used instead, and the report says so.
#pragma once

#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/class_map.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct WorldLoadOptions {
  std::vector<std::string> model_paths;  // folders holding model:// models; empty = the world's
                                         // ../models and $GAZEBO_MODEL_PATH
  bool skip_ground_plane = true;         // the simulator has its own floor plane
};

struct WorldLoadReport {
  int models_loaded = 0;
  int parts_loaded = 0;
  std::vector<std::string> loaded;       // "model_name -> class (parts)"
  std::vector<std::string> skipped;      // "what: why"
  std::vector<std::string> fallbacks;    // visual meshes replaced by collision geometry
};

Status LoadGazeboWorld(const std::string& world_path, const ClassMap& class_map,
                       const WorldLoadOptions& options, Scene* scene, WorldLoadReport* report);

}  // namespace asu::sim
