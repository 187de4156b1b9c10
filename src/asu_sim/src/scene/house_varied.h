// Internal to the house generator: the varied style's whole-house steps (dimensions drawn per
// house, the budget, screens on desks, clutter on tops, procedural textures).
#pragma once

#include <vector>

#include "house_layout.h"

namespace asu::sim::house {

// Ceiling height 2.3-3.2 m, wall thickness 0.08-0.25 m (at most twice the robot radius, as
// validate() demands) and door height 2.0-2.2 m (below the ceiling) drawn for one house.
HouseConfig VariedDimensions(const HouseConfig& config, Rng* rng);

// Drops the last-placed pieces (the extras come last) while the house, structure included, has
// more than 400 parts, 9000 triangles of primitives (library meshes have their own budget,
// house_library.h) or 12000 triangles in all: main furniture is not budgeted by
// house_furnish.cpp, and varied pieces have more parts than classic ones.
void TrimToBudget(const std::vector<SceneObject>& structure, Furnishing* furnishing);

// A screen (class television, our catalog's nearest class to a monitor) on the back of some desks,
// as an object of its own that stands on the desk (support_of), while the house stays within
// the renderer's part and triangle budget. A desk's first part is its top (MakeDesk builds it so).
void AddDeskScreens(const std::vector<SceneObject>& structure, Furnishing* furnishing, Rng* rng);

// Small clutter (books, boxes, vases, bowls, potted plants) on the top surface of some tables,
// desks (at the ends, clear of the screen), cabinets, night stands, dressers and low shelves, as
// parts of the piece it stands on, while the house stays within the part and triangle budget.
void AddSurfaceClutter(const std::vector<SceneObject>& structure, Furnishing* furnishing,
                       Rng* rng);

// Procedural textures (wood-like stripes, tiles, speckle) on some walls, floors, ceilings, doors
// and furniture; the parts of an object's main material (the colour of its first part) get the
// same pattern, its second colour a shade of that colour or a contrasting one.
void AddTextures(std::vector<SceneObject>* objects, Rng* rng);

// Pictures (a frame and a painted canvas, 2.5-4 cm deep, parts of the wall they hang on: our
// catalog has no picture class) on some ground-standing wall boxes, on a face that looks into a
// room, from 1.25 m up (above the robot) and clear of any piece standing in front, while the
// house stays within the hard budget.
void AddWallPictures(const std::vector<Room>& rooms, double wall_height_m,
                     std::vector<SceneObject>* objects, Rng* rng);

}  // namespace asu::sim::house
