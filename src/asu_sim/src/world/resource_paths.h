// Where Gazebo resources live: model:// folders and the mesh files that visuals and collisions
// name (model://NAME/..., file://..., absolute or relative paths). Internal to the world module.
#pragma once

#include <string>
#include <vector>

namespace asu::sim::world {

struct ResourcePaths {
  std::vector<std::string> model_dirs;  // folders holding model folders (model://NAME)
  std::string world_dir;                // the folder of the .world file
};

// options_model_paths when not empty; else <world_dir>/../models and the entries of
// $GAZEBO_MODEL_PATH, in that order. Folders that do not exist are dropped.
ResourcePaths MakeResourcePaths(const std::string& world_path,
                                const std::vector<std::string>& options_model_paths);

// The folder of model NAME for a "model://NAME" URI (empty when not found or not a model URI).
std::string FindModelDir(const ResourcePaths& paths, const std::string& uri);

// The model name in a "model://NAME[/...]" URI, empty for other URIs.
std::string ModelNameOfUri(const std::string& uri);

struct ResolvedFile {
  std::string path;            // the file found, empty when none
  bool case_mismatch = false;  // found only by ignoring the letter case of the file name
};

// Finds the file a mesh URI names. Relative paths (with or without file://) are tried, in order,
// against the folder of the SDF file that holds the mesh element, every model folder and its
// parent (Gazebo's "file://models/NAME/..." convention), the world's folder and its parent.
// Meshes authored on case-insensitive file systems often differ in case from the file on disk,
// so when no exact match exists a file whose name differs only in case is accepted and flagged.
ResolvedFile ResolveMeshUri(const ResourcePaths& paths, const std::string& uri,
                            const std::string& sdf_file_path);

}  // namespace asu::sim::world
