// Scene files: YAML, versioned (schema in docs/formats.md). Meshes are stored inline.
// Errors name the file and the line or field that is wrong.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_sim/scene.h"

namespace asu::sim {

constexpr int kSceneFileVersion = 1;

Status SaveScene(const Scene& scene, const std::string& path);
Status LoadScene(const std::string& path, Scene* scene);

}  // namespace asu::sim
