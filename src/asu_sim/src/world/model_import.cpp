#include "model_import.h"

#include <sdf/Collision.hh>
#include <sdf/Element.hh>
#include <sdf/Material.hh>
#include <sdf/Pbr.hh>
#include <sdf/SemanticPose.hh>
#include <sdf/Visual.hh>

#include <algorithm>
#include <cmath>

#include "resource_paths.h"

namespace asu::sim::world {

Isometry3d ToIsometry(const ignition::math::Pose3d& pose) {
  const ignition::math::Quaterniond& q = pose.Rot();
  return MakeIsometry(Vector3d(pose.Pos().X(), pose.Pos().Y(), pose.Pos().Z()),
                      Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()));
}

namespace {

// The SDF material's colour: diffuse if given, else ambient, else none.
std::optional<Rgb> MaterialRgb(const sdf::Material* material) {
  if (material == nullptr || !material->Element()) return std::nullopt;
  const sdf::ElementPtr element = material->Element();
  ignition::math::Color c;
  if (element->HasElement("diffuse")) {
    c = material->Diffuse();
  } else if (element->HasElement("ambient")) {
    c = material->Ambient();
  } else {
    return std::nullopt;
  }
  auto byte = [](float v) {
    return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
  };
  return Rgb{{byte(c.R()), byte(c.G()), byte(c.B())}};
}

// The texture maps of an SDF <pbr> material that are not on disk. Textures are not used (the
// material's colour is), so a missing one only goes to the report.
std::vector<std::string> MissingPbrMaps(const sdf::Material* material, const ResourcePaths& paths) {
  std::vector<std::string> missing;
  const sdf::Pbr* pbr = material ? material->PbrMaterial() : nullptr;
  if (pbr == nullptr) return missing;
  for (sdf::PbrWorkflowType type : {sdf::PbrWorkflowType::METAL, sdf::PbrWorkflowType::SPECULAR}) {
    const sdf::PbrWorkflow* w = pbr->Workflow(type);
    if (w == nullptr) continue;
    for (const std::string& map :
         {w->AlbedoMap(), w->NormalMap(), w->EnvironmentMap(), w->AmbientOcclusionMap(),
          w->RoughnessMap(), w->MetalnessMap(), w->EmissiveMap(), w->LightMap(),
          w->GlossinessMap(), w->SpecularMap()}) {
      if (map.empty()) continue;
      if (ResolveMeshUri(paths, map, material->FilePath()).path.empty()) missing.push_back(map);
    }
  }
  return missing;
}

}  // namespace

void ModelImporter::importModel(const sdf::Model& model, const Isometry3d& T_map_model,
                                const std::string& scope) {
  for (uint64_t i = 0; i < model.LinkCount(); ++i) {
    const sdf::Link& link = *model.LinkByIndex(i);
    ignition::math::Pose3d pose;
    const sdf::Errors errors = link.SemanticPose().Resolve(pose);
    const std::string link_scope = scope + "/" + link.Name();
    if (!errors.empty()) {
      report_->skipped.push_back(link_scope + ": pose not resolved (" + errors.front().Message() +
                                 ")");
      continue;
    }
    importLink(link, T_map_model * ToIsometry(pose), link_scope);
  }
  for (uint64_t i = 0; i < model.ModelCount(); ++i) {
    const sdf::Model& nested = *model.ModelByIndex(i);
    names_.push_back(nested.Name());
    addUriName(nested);
    ignition::math::Pose3d pose;
    const sdf::Errors errors = nested.SemanticPose().Resolve(pose);
    const std::string nested_scope = scope + "/" + nested.Name();
    if (!errors.empty()) {
      report_->skipped.push_back(nested_scope + ": pose not resolved (" + errors.front().Message() +
                                 ")");
      continue;
    }
    importModel(nested, T_map_model * ToIsometry(pose), nested_scope);
  }
}

void ModelImporter::addUriName(const sdf::Model& model) {
  const sdf::ElementPtr include = model.Element() ? model.Element()->GetIncludeElement() : nullptr;
  if (include && include->HasElement("uri")) {
    const std::string name = ModelNameOfUri(include->Get<std::string>("uri"));
    if (!name.empty()) uri_names_.push_back(name);
  }
}

std::vector<std::string> ModelImporter::classNames() const {
  std::vector<std::string> names = names_;
  names.insert(names.end(), uri_names_.begin(), uri_names_.end());
  return names;
}

void ModelImporter::importLink(const sdf::Link& link, const Isometry3d& T_map_link,
                               const std::string& scope) {
  std::vector<FailedVisual> failed;
  for (uint64_t i = 0; i < link.VisualCount(); ++i) {
    const sdf::Visual& visual = *link.VisualByIndex(i);
    const std::string visual_scope = scope + "/" + visual.Name();
    ignition::math::Pose3d pose;
    const sdf::Errors errors = visual.SemanticPose().Resolve(pose);
    if (!errors.empty()) {
      report_->skipped.push_back(visual_scope + ": pose not resolved (" + errors.front().Message() +
                                 ")");
      continue;
    }
    if (visual.Geom() == nullptr) {
      report_->skipped.push_back(visual_scope + ": no geometry");
      continue;
    }
    const std::optional<Rgb> rgb = MaterialRgb(visual.Material());
    for (const std::string& map : MissingPbrMaps(visual.Material(), *context_.paths)) {
      report_->warnings.push_back(visual_scope + ": texture " + map +
                                  " missing (textures are not used; geometry loaded)");
    }
    const GeometryResult r =
        AppendGeometryParts(*visual.Geom(), T_map_link * ToIsometry(pose), rgb, context_, &parts_);
    if (!r.note.empty()) report_->warnings.push_back(visual_scope + ": " + r.note);
    if (r.kind == GeometryResult::kSkipped) {
      report_->skipped.push_back(visual_scope + ": " + r.reason);
    }
    if (r.kind == GeometryResult::kMeshMissing || r.kind == GeometryResult::kMeshBad) {
      failed.push_back({visual_scope, "visual " + r.reason, rgb});
    }
  }
  if (!failed.empty()) useCollisions(link, T_map_link, scope, failed);
}

void ModelImporter::useCollisions(const sdf::Link& link, const Isometry3d& T_map_link,
                                  const std::string& scope,
                                  const std::vector<FailedVisual>& failed) {
  std::string used, problems;
  for (uint64_t i = 0; i < link.CollisionCount(); ++i) {
    const sdf::Collision& collision = *link.CollisionByIndex(i);
    ignition::math::Pose3d pose;
    const sdf::Errors errors = collision.SemanticPose().Resolve(pose);
    if (!errors.empty() || collision.Geom() == nullptr) {
      problems += (problems.empty() ? "" : ", ") + collision.Name() + ": " +
                  (errors.empty() ? "no geometry" : "pose not resolved");
      continue;
    }
    const std::size_t before = parts_.size();
    const GeometryResult r = AppendGeometryParts(*collision.Geom(), T_map_link * ToIsometry(pose),
                                                 failed.front().rgb, context_, &parts_);
    if (parts_.size() > before) {
      const std::string what =
          r.mesh_path.empty() ? DescribeGeometry(*collision.Geom()) : r.mesh_path;
      used += (used.empty() ? "" : ", ") + collision.Name() + " (" + what + ")";
      if (!r.note.empty()) {
        report_->warnings.push_back(scope + "/" + collision.Name() + ": " + r.note);
      }
    } else {
      problems += (problems.empty() ? "" : ", ") + collision.Name() + ": " + r.reason;
    }
  }
  for (const FailedVisual& f : failed) {
    if (!used.empty()) {
      report_->fallbacks.push_back(f.scope + ": " + f.reason + ", used collision " + used);
    } else {
      report_->skipped.push_back(f.scope + ": " + f.reason + "; no usable collision geometry" +
                                 (problems.empty() ? "" : " (" + problems + ")"));
    }
  }
}

}  // namespace asu::sim::world
