// Gazebo world import: an SDF .world (sdformat 12) with <include>d model:// models (nested
// models too), static <box>, <cylinder>, <sphere>, <capsule>, <ellipsoid> and <mesh> geometry
// (meshes read by Assimp: Collada, OBJ, STL; Collada <unit> applied, <up_axis> ignored as Gazebo
// does), poses composed (world <- model <- nested model <- link <- visual, relative_to honoured
// by sdformat). Each top-level model becomes one SceneObject, instance ids 1..N in file order,
// its class from its names through a ClassMap: the instance name first, then the names of the
// models inside it, then the model names of their model:// URIs; the first name a rule matches
// decides, else the map's default. Visual geometry is used; when a visual mesh file is missing
// or unreadable, the collision geometry of the same link is used instead, and the report says so.
//
// Scene fields set: name (the world's), source (the path), objects, skipped (= report.skipped),
// rooms empty, wall_height_m (highest top of a wall-class object; unchanged default without
// walls), floor_area_m2 (footprint of floor-class geometry on a grid of layout_cell_m, or the xy
// bounding box of all geometry when no object is floor-class), start_pose (the free cell nearest
// to the floor's centre where a robot of robot_radius_m touches nothing below robot_height_m).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/class_map.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct WorldLoadOptions {
  std::vector<std::string> model_paths;  // folders holding model:// models; empty = the world's
                                         // ../models and $GAZEBO_MODEL_PATH
  bool skip_ground_plane = true;         // the simulator has its own floor plane
  double robot_radius_m = 0.2;           // for the start pose search
  double robot_height_m = 1.2;           // objects above this do not block the start pose
  double layout_cell_m = 0.1;            // grid of the floor footprint and start pose search
  // Models with geometry farther than this from the origin on any axis are skipped: a
  // room-scale scene has none, and one stray model (the bookstore has a book at z = 343 km)
  // would stretch every bound taken from the scene.
  double max_coordinate_m = 1000.0;
  Status validate() const;
};

struct WorldLoadReport {
  int models_loaded = 0;
  int parts_loaded = 0;
  std::size_t triangles = 0;           // of the loaded meshes, primitives not counted
  int mesh_files_read = 0;             // distinct (file, scale) pairs read by Assimp
  std::vector<std::string> loaded;     // "model_name -> class (parts)"
  std::vector<std::string> skipped;    // "what: why"
  std::vector<std::string> fallbacks;  // visual meshes replaced by collision geometry
  std::vector<std::string> warnings;   // loaded, but worth a look: invalid inertia, a missing
                                       // texture, a file name whose case differs, sdformat's
                                       // messages
  double free_floor_area_m2 = 0.0;     // floor not covered by objects below robot_height_m
  bool start_pose_free = false;        // false: no free spot, start_pose is the floor centre
};

// Worlds load as Gazebo loads them: only a file that cannot be parsed (the world's or an included
// model's: not XML, or against the SDF schema, e.g. <size>1 1</size>) or a world with nothing
// loadable fails, with an error naming the file and line. What sdformat reports for a world it
// did build does not fail the load: an <include> whose model:// model is not on the machine goes
// to report->skipped ("include model://X (file:line): not found in <folders>"); a link with an
// invalid inertia (a zero moment, a missing izz: only geometry is used), a duplicate name and
// sdformat's other messages go to report->warnings with file:line. A missing visual mesh falls
// back to the collision (report->fallbacks) or skips the part; a missing texture (of a mesh file
// or an SDF <pbr> map) is a warning, textures being never read. On error *scene is left
// unchanged; *report is filled when the world was parsed (what was skipped, and why). Not to be
// called from two threads at once: sdformat's console, which this routes into the report and
// the error messages while loading, is process-wide.
Status LoadGazeboWorld(const std::string& world_path, const ClassMap& class_map,
                       const WorldLoadOptions& options, Scene* scene, WorldLoadReport* report);

}  // namespace asu::sim
