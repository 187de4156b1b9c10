// Furniture models that other people made (Gazebo model folders), ready for the house generator:
// data only, no Assimp or sdformat (those are in model_library_loader.h, the world layer).
//
// A LibraryModel is in the furniture frame of the house generator: origin at the centre of its
// footprint on the floor, z up, +y its front (what faces into the room), -y its back (what
// stands against a wall). Every part is a triangle mesh (kMesh) with an identity pose, its
// vertices in that frame: primitives of the source model are tessellated on load, so that a
// per-axis scale is a plain product of the vertex coordinates.
//
// Heading rule (Gazebo models face +x, -x, +y or -y as their authors pleased), applied by
// MakeLibraryModel on a quarter-turn grid:
//  - "lean" is the area-weighted xy centroid of the model's surface in the upper 40 % of its
//    height (triangles split into pieces of <= 5 cm first, so that the triangulation does not
//    matter), relative to the footprint centre and divided by the footprint half extents;
//  - chairs and sofas: the back is the footprint side the lean points to most (the backrest is
//    the tall part), when that lean is at least kMinBackLean; else as for other classes;
//  - every other class: the longer side goes along x, and of the two long sides the one the lean
//    points to is the back (no turn when the lean is below kMinBackLean).
// The model is then turned so that its back is -y.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct LibraryModel {
  std::string name;       // the model folder's name, e.g. "ikea_folke_chair"
  ClassId class_id = 0;   // asu_core catalog id, a furniture class
  std::vector<Part> parts;  // kMesh parts, identity pose, in the furniture frame (see above)
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounds of the parts (x width, y depth, z)
  // The scale range the generator may draw from: about +-15 %, narrowed so that the height stays
  // within what the class plausibly has (LibraryHeightRangeM); both equal when the model had to
  // be brought into that range.
  double min_scale = 1.0, max_scale = 1.0;
  std::size_t triangles = 0;             // after decimation, all parts
  std::size_t source_triangles = 0;      // as loaded, before decimation
  double heading_rad = 0.0;              // the turn about z applied by the heading rule
};

struct ModelLibrary {
  std::vector<LibraryModel> models;
};

// How MakeLibraryModel prepares a model.
struct LibraryModelOptions {
  std::size_t max_triangles = 1200;  // per model; coarser decimation until it fits
  double decimation_cell_m = 0.02;   // first grid cell tried when a model has more triangles
  double scale_spread = 0.15;        // scale drawn from [1 - spread, 1 + spread] (then clamped)
  Status validate() const;
};

constexpr double kMinBackLean = 0.1;

// Classes a library model may have: furniture, not structure (wall, floor, ceiling, door) and
// not unlabeled.
bool IsFurnitureClass(ClassId class_id);

// The plausible height range of a piece of furniture of the class, [lo, hi] metres; hi <= 2.4
// so that every piece fits under the generator's 2.6 m ceiling.
void LibraryHeightRangeM(ClassId class_id, double* lo_m, double* hi_m);

// Builds a library model from parts in the source model's frame (z up, any heading, anywhere):
// tessellates primitives (16 segments), decimates to options.max_triangles, applies the heading
// rule, moves the footprint centre to the origin and the bottom to z = 0, records the size and
// the scale range. Fails (naming the model) on an invalid class, no triangles, non-finite
// coordinates or a model flatter than 1 cm.
Status MakeLibraryModel(const std::string& name, ClassId class_id, const std::vector<Part>& parts,
                        const LibraryModelOptions& options, LibraryModel* out);

// The models of a class in the library, in library order.
std::vector<const LibraryModel*> LibraryModelsOfClass(const ModelLibrary& library,
                                                      ClassId class_id);

}  // namespace asu::sim
