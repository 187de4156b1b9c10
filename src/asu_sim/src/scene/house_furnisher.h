// Internal to the house generator: places furniture in one room. Every piece is tried at
// candidate poses (against a wall, beside or facing a piece already placed, or free in the
// room); a pose is taken when the footprint lies inside the room, keeps a gap to the other pieces
// and out of the door zones, and the room's free space (for the robot radius plus clearance)
// still joins all its doorways in one component holding most of the room's free floor. So the
// corridors stay open by construction.
#pragma once

#include <optional>
#include <vector>

#include "asu_sim/navigability.h"
#include "house_layout.h"

namespace asu::sim::house {

class RoomFurnisher {
 public:
  // grid: the room's free space with its walls and doors already marked; anchors: points just
  // inside each of its doorways, which must stay connected.
  RoomFurnisher(const LayoutRoom& room, std::vector<Footprint> keep_out,
                std::vector<Eigen::Vector2d> anchors, FreeSpaceGrid grid, double nav_radius_m,
                Rng* rng);

  std::vector<SceneObject>& objects() { return objects_; }
  double longestWallM() const { return room_.interior_m.sizes().maxCoeff(); }
  double shortestWallM() const { return room_.interior_m.sizes().minCoeff(); }

  // The placement strategies; each returns the pose taken, or nothing when no pose fitted.
  // Sides: 0 south (y min), 1 east (x max), 2 north (y max), 3 west (x min). A piece against a
  // side has its back to that wall; along_m is where along the wall (random when not given).
  std::optional<Pose2d> onWall(const FurnitureModel& m, int side, std::optional<double> along_m);
  // Against any wall, longer walls more often.
  std::optional<Pose2d> onAnyWall(const FurnitureModel& m);
  // Anywhere in the room, at any yaw or at a multiple of 90 degrees.
  std::optional<Pose2d> anywhere(const FurnitureModel& m, bool free_yaw);
  // At an offset and turn in the anchor pose's frame.
  std::optional<Pose2d> beside(const FurnitureModel& m, const Pose2d& anchor,
                               const Eigen::Vector2d& offset, double yaw_offset_rad);
  // Outside the anchor piece's side `dir` (a unit axis of the anchor's frame), gap_m from it and
  // shifted by shift_m along that side, turned to face the anchor up to max_turn_rad off square.
  std::optional<Pose2d> facing(const FurnitureModel& m, const Pose2d& anchor,
                               const Eigen::Vector2d& anchor_half_m, const Eigen::Vector2d& dir,
                               double shift_m, double gap_m, double max_turn_rad);

  // Placing a group (a table and its chairs) is all or nothing: save, try, restore on failure.
  struct Checkpoint {
    FreeSpaceGrid grid;
    std::size_t count;
  };
  Checkpoint save() const { return {grid_, placed_.size()}; }
  void restore(const Checkpoint& c);

  // The wall a wall-placed pose stands against (the inverse of onWall's yaw choice).
  static int sideOf(const Pose2d& pose);

 private:
  bool fits(const Footprint& f) const;
  bool navigable(const FreeSpaceGrid& g) const;
  bool place(const FurnitureModel& m, const Pose2d& pose);

  const LayoutRoom& room_;
  std::vector<Footprint> keep_out_, placed_;
  std::vector<Eigen::Vector2d> anchors_;
  FreeSpaceGrid grid_;
  double nav_radius_m_;
  Rng* rng_;
  std::vector<SceneObject> objects_;
};

}  // namespace asu::sim::house
