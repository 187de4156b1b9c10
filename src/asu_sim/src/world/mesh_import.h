// Mesh files (Collada, OBJ, STL) read with Assimp into triangle meshes in the geometry frame:
// metres, the file's node transforms and Collada <unit> applied, the SDF <scale> applied.
// Collada <up_axis> is ignored, as Gazebo does: Gazebo renders a mesh's coordinates as they are
// (z up), while Assimp would by default rotate Z_UP files to its own Y-up convention and stand
// every piece of furniture on its side. Internal to the world module.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/scene.h"

namespace asu::sim::world {

// The triangles of one material colour. has_rgb is false for geometry whose material has no
// colour of its own (Assimp's default material, or a texture-only one).
struct MeshGroup {
  std::shared_ptr<const TriangleMesh> mesh;
  bool has_rgb = false;
  Rgb rgb = {{0, 0, 0}};
};

struct MeshRequest {
  std::string path;                                 // an existing file
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // SDF <scale>, applied in the geometry frame
  std::string submesh;                              // only the Assimp mesh of this name, if set
  bool center_submesh = false;  // move that submesh's bounds centre to the origin
};

// Reads each (file, scale, submesh) once; instances of one model share the meshes.
class MeshCache {
 public:
  // Returns the groups (valid as long as the cache) or why the file could not be used.
  Status load(const MeshRequest& request, const std::vector<MeshGroup>** groups);
  int filesRead() const { return files_read_; }
  // The texture files that the meshes read so far name but that are not on disk, by mesh file.
  // Textures are never read (colours come from materials), so this is only for the report.
  const std::map<std::string, std::set<std::string>>& missingTextures() const {
    return missing_textures_;
  }

 private:
  struct Entry {
    Status status = Status::Ok();
    std::vector<MeshGroup> groups;
  };
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::set<std::string>> missing_textures_;
  int files_read_ = 0;
};

}  // namespace asu::sim::world
