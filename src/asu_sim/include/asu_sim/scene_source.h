// One entry point for "give me a scene": a generated house (seed), a scene file (.yaml/.yml) or a
// Gazebo world (.world/.sdf). Used by the node, the scene tool and the benchmarks alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct SceneRequest {
  std::string path;            // empty = generate
  std::uint32_t seed = 1;
  HouseConfig house;           // for generated houses
  std::string class_map_path;  // for worlds; empty = DefaultClassMapPath()
};

// The class map shipped with asu_sim (config/class_map.yaml in the package's source or share folder).
std::string DefaultClassMapPath();

// Loads or generates the scene; report gets human-readable lines (what was loaded, skipped, why).
Status LoadSceneFromRequest(const SceneRequest& request, Scene* scene,
                            std::vector<std::string>* report);

}  // namespace asu::sim
