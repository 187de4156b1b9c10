// Loads a folder of Gazebo model folders (e.g. ../shared/models/pal_furniture) as a ModelLibrary
// for the house generator. Each subfolder with a model.config (its best <sdf> file, as sdformat
// picks it) or a model.sdf is a model: its visual geometry is read as the world loader reads it
// (sdformat 12, Assimp meshes, model:// URIs resolved in the folder, collision geometry where a
// visual mesh fails), classified by the folder name, then the SDF model name, then the names of
// nested models and their URIs (first name a rule matches), and prepared by MakeLibraryModel
// (decimated to a triangle cap, turned to the furniture frame; see model_library.h).
// Subfolders that are not models, models of no furniture class, without loadable geometry or
// that fail to parse are skipped with a warning naming the folder.
#pragma once

#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/class_map.h"
#include "asu_sim/model_library.h"

namespace asu::sim {

struct ModelLibraryOptions {
  // Model folder names (shell globs, case-insensitive). include empty: every folder; a folder
  // that an exclude pattern matches is left out (silently: a filter is not a problem).
  std::vector<std::string> include;
  std::vector<std::string> exclude;
  // A ClassMap file (class_map.h format); empty: DefaultLibraryClassMap(). The shipped
  // config/pal_furniture_classes.yaml names the 26 PAL models one by one.
  std::string class_map_path;
  LibraryModelOptions model;  // triangle cap, decimation, scale spread
  Status validate() const;
};

// The built-in class map: the PAL furniture names whose class the generic words would get wrong
// (arm_chair is a sofa, bench a chair, closet/wardrobe/sideboard cabinets, tv a television), then
// the generic furniture words of config/class_map.yaml; names that match none are skipped.
ClassMap DefaultLibraryClassMap();

// Errors (naming the folder or file): invalid options, dir missing or not a folder, an
// unreadable class map, no usable model in dir (the first warning says why). warnings may be
// null. On error *out is left unchanged.
Status LoadModelLibrary(const std::string& dir, const ModelLibraryOptions& options,
                        ModelLibrary* out, std::vector<std::string>* warnings);

}  // namespace asu::sim
