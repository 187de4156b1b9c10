// The parts of one top-level SDF model: its links' visuals (or, where a visual mesh fails,
// the link's collisions) and those of the models nested in it, in the map frame, plus the names
// it can be classified by. Internal to the world module.
#pragma once

#include <sdf/Link.hh>
#include <sdf/Model.hh>

#include <ignition/math/Pose3.hh>
#include <optional>
#include <string>
#include <vector>

#include "asu_sim/world_loader.h"
#include "geometry_import.h"

namespace asu::sim::world {

Isometry3d ToIsometry(const ignition::math::Pose3d& pose);

class ModelImporter {
 public:
  ModelImporter(const GeometryContext& context, WorldLoadReport* report)
      : context_(context), report_(report) {}

  // Appends the parts of model (placed at T_map_model) and of its nested models; scope names
  // the model in report lines ("outer/nested/link/visual: why").
  void importModel(const sdf::Model& model, const Isometry3d& T_map_model,
                   const std::string& scope);
  // Remembers the model name of model's model:// URI, when it was included from one.
  void addUriName(const sdf::Model& model);

  std::vector<Part>& parts() { return parts_; }
  // The names to classify by, most specific first: nested model names, then URI model names.
  std::vector<std::string> classNames() const;

 private:
  struct FailedVisual {
    std::string scope;
    std::string reason;
    std::optional<Rgb> rgb;
  };

  void importLink(const sdf::Link& link, const Isometry3d& T_map_link, const std::string& scope);
  // Stands in for the link's failed visuals with all of its collision geometry (once, however
  // many visuals failed: SDF does not pair visuals with collisions).
  void useCollisions(const sdf::Link& link, const Isometry3d& T_map_link, const std::string& scope,
                     const std::vector<FailedVisual>& failed);

  const GeometryContext& context_;
  WorldLoadReport* report_;
  std::vector<Part> parts_;
  std::vector<std::string> names_;
  std::vector<std::string> uri_names_;
};

}  // namespace asu::sim::world
