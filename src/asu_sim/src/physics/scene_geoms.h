// Private to the physics module: ODE set-up shared by its sources and the scene's static collision
// geometry (every part of every object except floor and ceiling, as geoms without bodies).
#pragma once

#include <ode/ode.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "asu_sim/scene.h"

namespace asu::sim::physics {

// dInitODE2 once per process (thread-safe). ODE is never closed: worlds may live until exit.
void EnsureOdeInitialised();

// What a static geom belongs to; dGeomGetData of every static geom points to one of these.
struct StaticObjectInfo {
  std::size_t object_index = 0;  // index into Scene::objects
  InstanceId instance_id = 0;
  ClassId class_id = 0;
  std::string name;
};

// The scene's static geoms in one space built for many geoms and few queries. Owns the geoms,
// the trimesh data and the vertex/index arrays ODE reads from (they must outlive the geoms).
class StaticSceneGeoms {
 public:
  explicit StaticSceneGeoms(const Scene& scene);
  ~StaticSceneGeoms();
  StaticSceneGeoms(const StaticSceneGeoms&) = delete;
  StaticSceneGeoms& operator=(const StaticSceneGeoms&) = delete;

  dSpaceID space() const { return space_; }
  std::size_t numGeoms() const { return num_geoms_; }
  // Parts left out because their data was unusable (non-finite pose, non-positive size, empty or
  // malformed mesh); the rest of the scene still collides.
  std::size_t numSkippedParts() const { return num_skipped_parts_; }

 private:
  struct MeshBuffers {
    std::vector<dReal> vertices;     // x, y, z per vertex, part frame
    std::vector<dTriIndex> indices;  // three per triangle
    dTriMeshDataID data = nullptr;
  };

  dGeomID createGeom(const Part& part);

  dSpaceID space_ = nullptr;
  std::vector<StaticObjectInfo> objects_;  // reserved up front: geoms hold pointers into it
  std::vector<std::unique_ptr<MeshBuffers>> meshes_;
  std::size_t num_geoms_ = 0;
  std::size_t num_skipped_parts_ = 0;
};

}  // namespace asu::sim::physics
