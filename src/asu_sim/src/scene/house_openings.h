// Internal to the house generator: wall geometry helpers shared by the structure builder, and the
// varied style's windows and columns.
#pragma once

#include <vector>

#include "house_layout.h"

namespace asu::sim::house {

// A 2-D rectangle given along and across a wall of the given axis (map frame).
Eigen::AlignedBox2d SpanRect(int axis, double along0, double along1, double across0,
                             double across1);
// A box over the rectangle from z0 to z1.
Part SlabPart(const Eigen::AlignedBox2d& rect, double z0, double z1, const Rgb& rgb);
Footprint RectFootprint(const Eigen::AlignedBox2d& rect);

// A hole in a wall run on line (axis, line_m), spanning [lo_m, hi_m] along it and [bottom_m,
// top_m] in height: a doorway when bottom_m is 0, else a window.
struct Opening {
  double lo_m = 0.0, hi_m = 0.0, bottom_m = 0.0, top_m = 0.0;
  int axis = 0;
  double line_m = 0.0;
};

// Windows in the outer walls: up to two per outside wall of a room, 0.3 m or more from its
// corners, sills 0.3 to 1 m high, at most kMaxWindows per house.
std::vector<Opening> PlanWindows(const HouseConfig& config, const HouseLayout& layout, Rng* rng);

// The parts that fill a window opening of a wall thickness_m thick and wall_height_m high: the
// wall below the sill and above the head (wall_rgb), a frame filling the hole in the middle of
// the wall and a glass pane set in it, so the house stays closed. All belong to the wall.
void AddWindowParts(int axis, double line_m, double thickness_m, double wall_height_m,
                    const Opening& w, const Rgb& wall_rgb, Rng* rng, std::vector<Part>* parts);

// A rug (part of the floor, class floor: the robot drives over it) lying somewhere in the room
// interior, in a wide colour, often patterned.
Part RugPart(const Eigen::AlignedBox2d& interior_m, Rng* rng);

// Free-standing columns (boxes or cylinders, class wall, floor to ceiling) in some of the rooms
// at least 3.6 m wide, 1 m or more from every wall and clear of the doorway zones; each column's
// footprint joins its room's keep-out list.
void AddColumns(const HouseConfig& config, const HouseLayout& layout, Rng* rng,
                std::vector<SceneObject>* objects, std::vector<std::vector<Footprint>>* keep_out);

}  // namespace asu::sim::house
