#include "mesh_import.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace asu::sim::world {

namespace {

// Assimp names the material it invents for files without one (STL, OBJ without .mtl) this way;
// its colour is Assimp's choice, not the author's.
const char kAssimpDefaultMaterial[] = "DefaultMaterial";

std::uint8_t ToByte(float c) {
  return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f)));
}

void MaterialColour(const aiMaterial* material, bool* has_rgb, Rgb* rgb) {
  *has_rgb = false;
  if (material == nullptr) return;
  aiString name;
  if (material->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
      name == aiString(kAssimpDefaultMaterial)) {
    return;
  }
  // A textured material's diffuse colour is only the texture's tint (white, as a rule); the
  // texture's own colours are not read, so such geometry counts as colourless.
  if (material->GetTextureCount(aiTextureType_DIFFUSE) > 0) return;
  aiColor4D colour;
  if (material->Get(AI_MATKEY_COLOR_DIFFUSE, colour) != AI_SUCCESS) return;
  *has_rgb = true;
  *rgb = {{ToByte(colour.r), ToByte(colour.g), ToByte(colour.b)}};
}

// Triangles gathered per colour while walking the node tree.
struct GroupBuilder {
  bool has_rgb = false;
  Rgb rgb = {{0, 0, 0}};
  TriangleMesh mesh;
};

class SceneFlattener {
 public:
  SceneFlattener(const aiScene& scene, const std::string& submesh)
      : scene_(scene), submesh_(submesh) {}

  // Appends every triangle of the node and its children, in the root's frame.
  void walk(const aiNode& node, const aiMatrix4x4& T_root_parent) {
    const aiMatrix4x4 T_root_node = T_root_parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[i]];
      if (!submesh_.empty() && submesh_ != mesh.mName.C_Str()) continue;
      appendMesh(mesh, T_root_node);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) walk(*node.mChildren[i], T_root_node);
  }

  std::vector<GroupBuilder>& groups() { return groups_; }

 private:
  GroupBuilder& groupFor(unsigned material_index) {
    bool has_rgb = false;
    Rgb rgb = {{0, 0, 0}};
    if (material_index < scene_.mNumMaterials) {
      MaterialColour(scene_.mMaterials[material_index], &has_rgb, &rgb);
    }
    for (GroupBuilder& g : groups_) {
      if (g.has_rgb == has_rgb && (!has_rgb || g.rgb == rgb)) return g;
    }
    groups_.push_back({has_rgb, rgb, {}});
    return groups_.back();
  }

  void appendMesh(const aiMesh& mesh, const aiMatrix4x4& T_root_mesh) {
    GroupBuilder& group = groupFor(mesh.mMaterialIndex);
    const int base = static_cast<int>(group.mesh.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = T_root_mesh * mesh.mVertices[v];
      group.mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      group.mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                        base + static_cast<int>(face.mIndices[1]),
                                        base + static_cast<int>(face.mIndices[2]));
    }
  }

  const aiScene& scene_;
  const std::string& submesh_;
  std::vector<GroupBuilder> groups_;
};

// The texture files the scene's materials name that do not exist, as the file names them
// (relative paths taken from the mesh file's folder; embedded "*N" textures are in the file).
void FindMissingTextures(const aiScene& scene, const std::string& mesh_path,
                         std::set<std::string>* missing) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(mesh_path).parent_path();
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    const aiMaterial* material = scene.mMaterials[m];
    for (int type = aiTextureType_NONE + 1; type <= aiTextureType_UNKNOWN; ++type) {
      const aiTextureType t = static_cast<aiTextureType>(type);
      for (unsigned i = 0; i < material->GetTextureCount(t); ++i) {
        aiString path;
        if (material->GetTexture(t, i, &path) != AI_SUCCESS || path.length == 0) continue;
        std::string name = path.C_Str();
        if (name[0] == '*' || scene.GetEmbeddedTexture(path.C_Str()) != nullptr) continue;
        std::string file = name;
        if (file.rfind("file://", 0) == 0) file = file.substr(7);
        const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : dir / file;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) missing->insert(name);
      }
    }
  }
}

bool AllFinite(const TriangleMesh& mesh) {
  return std::all_of(mesh.vertices.begin(), mesh.vertices.end(),
                     [](const Eigen::Vector3f& v) { return v.allFinite(); });
}

Status ReadMesh(const MeshRequest& request, std::vector<MeshGroup>* out,
                std::set<std::string>* missing_textures) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(request.path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                          aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    return Status::Error(std::string("unreadable (") + importer.GetErrorString() + ")");
  }
  FindMissingTextures(*scene, request.path, missing_textures);
  SceneFlattener flattener(*scene, request.submesh);
  flattener.walk(*scene->mRootNode, aiMatrix4x4());

  std::vector<GroupBuilder>& groups = flattener.groups();
  if (request.center_submesh && !request.submesh.empty()) {
    Eigen::AlignedBox3f box;
    for (const GroupBuilder& g : groups) {
      for (const Eigen::Vector3f& v : g.mesh.vertices) box.extend(v);
    }
    if (!box.isEmpty()) {
      const Eigen::Vector3f centre = box.center();
      for (GroupBuilder& g : groups) {
        for (Eigen::Vector3f& v : g.mesh.vertices) v -= centre;
      }
    }
  }
  const Eigen::Vector3f scale = request.scale.cast<float>();
  for (GroupBuilder& g : groups) {
    if (g.mesh.triangles.empty()) continue;
    for (Eigen::Vector3f& v : g.mesh.vertices) v = v.cwiseProduct(scale);
    if (!AllFinite(g.mesh)) return Status::Error("has non-finite vertex coordinates");
    MeshGroup group;
    group.has_rgb = g.has_rgb;
    group.rgb = g.rgb;
    group.mesh = std::make_shared<const TriangleMesh>(std::move(g.mesh));
    out->push_back(std::move(group));
  }
  if (out->empty()) {
    return Status::Error(request.submesh.empty()
                             ? "has no triangles"
                             : "has no triangles in submesh '" + request.submesh + "'");
  }
  return Status::Ok();
}

}  // namespace

Status MeshCache::load(const MeshRequest& request, const std::vector<MeshGroup>** groups) {
  std::ostringstream key;
  key.precision(17);
  key << request.path << '|' << request.scale.x() << ' ' << request.scale.y() << ' '
      << request.scale.z() << '|' << request.submesh << '|' << request.center_submesh;
  auto it = entries_.find(key.str());
  if (it == entries_.end()) {
    Entry entry;
    std::set<std::string> missing;
    entry.status = ReadMesh(request, &entry.groups, &missing);
    if (!missing.empty()) missing_textures_[request.path].insert(missing.begin(), missing.end());
    ++files_read_;
    it = entries_.emplace(key.str(), std::move(entry)).first;
  }
  *groups = &it->second.groups;
  return it->second.status;
}

}  // namespace asu::sim::world
