// One SDF <geometry> (of a visual or a collision) turned into scene parts. Internal to the
// world module.
#pragma once

#include <sdf/Geometry.hh>

#include <optional>
#include <string>
#include <vector>

#include "asu_sim/scene.h"
#include "mesh_import.h"
#include "resource_paths.h"

namespace asu::sim::world {

struct GeometryContext {
  const ResourcePaths* paths = nullptr;
  MeshCache* meshes = nullptr;
  bool skip_planes = true;
};

struct GeometryResult {
  enum Kind {
    kOk,           // parts appended
    kSkipped,      // nothing appended on purpose (a plane, an unsupported shape): reason says why
    kMeshMissing,  // the mesh file is not there: reason names the URI
    kMeshBad,      // the mesh file is there but unusable: reason names the file and the error
  };
  Kind kind = kOk;
  std::string reason;
  std::string mesh_path;  // the mesh file used or tried (meshes only)
  std::string note;       // something worth reporting although parts were made
};

// Appends the parts of geometry placed at T_map_geometry. rgb, when set, is the SDF material
// colour and wins over a mesh's own colours; parts without either are grey.
GeometryResult AppendGeometryParts(const sdf::Geometry& geometry, const Isometry3d& T_map_geometry,
                                   const std::optional<Rgb>& rgb, const GeometryContext& context,
                                   std::vector<Part>* parts);

// A short description of a geometry for messages: "box", "mesh <uri>", ...
std::string DescribeGeometry(const sdf::Geometry& geometry);

}  // namespace asu::sim::world
