#include "asu_sim/navigability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace asu::sim {
namespace {

SceneObject Object(SemanticClass c, InstanceId id) {
  SceneObject o;
  o.class_id = ToId(c);
  o.instance_id = id;
  return o;
}

Part Box(const Vector3d& centre, const Vector3d& size, double yaw_rad = 0.0) {
  Part p;
  p.shape = ShapeType::kBox;
  p.T_map_part = MakeIsometryRpy(centre, 0.0, 0.0, yaw_rad);
  p.size_m = size;
  return p;
}

Room MakeRoom(const std::string& name, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  Room r;
  r.name = name;
  r.min_m = lo;
  r.max_m = hi;
  return r;
}

// Two 4 x 4 m rooms side by side, x in [0, 4] and [4.1, 8.1], y in [0, 4], with outer walls and
// a 0.1 m wall between them at x = 4.05: closed, or with a doorway y in [1.5, 2.5].
Scene TwoRooms(bool doorway) {
  Scene s;
  s.rooms = {MakeRoom("a", {0.0, 0.0}, {4.0, 4.0}), MakeRoom("b", {4.1, 0.0}, {8.1, 4.0})};
  SceneObject walls = Object(SemanticClass::kWall, 1);
  walls.parts.push_back(Box({4.05, -0.05, 1.3}, {8.3, 0.1, 2.6}));
  walls.parts.push_back(Box({4.05, 4.05, 1.3}, {8.3, 0.1, 2.6}));
  walls.parts.push_back(Box({-0.05, 2.0, 1.3}, {0.1, 4.0, 2.6}));
  walls.parts.push_back(Box({8.15, 2.0, 1.3}, {0.1, 4.0, 2.6}));
  if (doorway) {
    walls.parts.push_back(Box({4.05, 0.75, 1.3}, {0.1, 1.5, 2.6}));
    walls.parts.push_back(Box({4.05, 3.25, 1.3}, {0.1, 1.5, 2.6}));
    walls.parts.push_back(Box({4.05, 2.0, 2.35}, {0.1, 1.0, 0.5}));  // lintel, above the robot
  } else {
    walls.parts.push_back(Box({4.05, 2.0, 1.3}, {0.1, 4.0, 2.6}));
  }
  s.objects.push_back(walls);
  SceneObject floor = Object(SemanticClass::kFloor, 2);
  floor.parts.push_back(Box({4.05, 2.0, -0.025}, {8.2, 4.1, 0.05}));
  s.objects.push_back(floor);
  s.start_pose = {1.0, 1.0, 0.0};
  return s;
}

TEST(Navigability, ClosedWallMakesTheSecondRoomUnreachable) {
  const Scene s = TwoRooms(false);
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2);
  EXPECT_TRUE(grid.isFree({1.0, 1.0}));
  EXPECT_TRUE(grid.isFree({6.0, 2.0}));  // free, but cut off
  EXPECT_EQ(UnreachableRooms(s, grid), std::vector<int>({1}));
  EXPECT_EQ(LabelFreeComponents(grid).size.size(), 2u);
}

TEST(Navigability, DoorwayJoinsTheRooms) {
  const Scene s = TwoRooms(true);
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2);
  EXPECT_TRUE(grid.isFree({4.05, 2.0}));   // in the opening, 0.5 m from both jambs
  EXPECT_FALSE(grid.isFree({4.05, 1.6}));  // 0.1 m from a jamb's end face
  EXPECT_TRUE(UnreachableRooms(s, grid).empty());
  EXPECT_EQ(LabelFreeComponents(grid).size.size(), 1u);
  // A robot wider than the opening cannot pass.
  const FreeSpaceGrid wide = BuildFreeSpaceGrid(s, 0.55);
  EXPECT_EQ(UnreachableRooms(s, wide), std::vector<int>({1}));
}

// isFree() answers for the cell containing the point, whose centre may lie up to 0.025 m away
// on each axis: the expectations keep more than that margin from the radius.
TEST(Navigability, CellsNearObstaclesAreBlockedByTheRadius) {
  Scene s = TwoRooms(true);
  const FreeSpaceGrid empty = BuildFreeSpaceGrid(s, 0.2);
  // Inner wall faces at x = 0 (west wall): centres closer than 0.2 m are blocked.
  EXPECT_FALSE(empty.isFree({0.125, 2.0}));
  EXPECT_TRUE(empty.isFree({0.26, 2.0}));
  SceneObject table = Object(SemanticClass::kTable, 3);
  table.parts.push_back(Box({2.0, 2.0, 0.375}, {1.0, 0.6, 0.75}));  // axis aligned
  s.objects.push_back(table);
  SceneObject plant = Object(SemanticClass::kPlant, 4);
  Part pot;
  pot.shape = ShapeType::kCylinder;
  pot.T_map_part = MakeIsometryRpy({6.0, 1.0, 0.2}, 0, 0, 0);
  pot.size_m = {0.3, 0.3, 0.4};
  plant.parts.push_back(pot);
  s.objects.push_back(plant);
  SceneObject shelf = Object(SemanticClass::kCabinet, 5);
  shelf.parts.push_back(Box({6.0, 3.0, 1.5}, {1.0, 0.4, 0.2}));     // wall-mounted above 1.2 m
  shelf.parts.push_back(Box({3.0, 3.3, 0.005}, {1.0, 1.0, 0.01}));  // a rug-thin board
  s.objects.push_back(shelf);
  SceneObject tilted = Object(SemanticClass::kOtherFurniture, 6);
  tilted.parts.push_back(Box({7.0, 2.0, 0.5}, {1.0, 0.2, 1.0}, M_PI / 4));
  s.objects.push_back(tilted);
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2);
  EXPECT_FALSE(grid.isFree({2.0, 2.0}));
  EXPECT_FALSE(grid.isFree({2.65, 2.0}));   // 0.15 m beyond the table's +x edge
  EXPECT_TRUE(grid.isFree({2.76, 2.0}));    // 0.26 m beyond
  EXPECT_FALSE(grid.isFree({2.58, 2.42}));  // 0.14 m from the corner (2.5, 2.3)
  EXPECT_TRUE(grid.isFree({2.7, 2.5}));     // 0.28 m from the corner
  EXPECT_FALSE(grid.isFree({6.44, 1.0}));   // 0.44 < 0.3 + 0.2 from the pot's axis
  EXPECT_TRUE(grid.isFree({6.56, 1.0}));
  EXPECT_TRUE(grid.isFree({6.0, 3.0}));  // under the shelf
  EXPECT_TRUE(grid.isFree({3.0, 3.3}));  // on the board
  // The box turned 45 deg: its long axis runs along (1, 1). A point along the long axis 0.6 m
  // out is within the 0.5 m half length + radius; one 0.35 m off across the axis is not.
  const Eigen::Vector2d along(std::sqrt(0.5), std::sqrt(0.5)),
      across(-std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_FALSE(grid.isFree(Eigen::Vector2d(7.0, 2.0) + 0.6 * along));
  EXPECT_TRUE(grid.isFree(Eigen::Vector2d(7.0, 2.0) + 0.35 * across));
  EXPECT_FALSE(grid.isFree(Eigen::Vector2d(7.0, 2.0) + 0.25 * across));
  // Floors never block, and nothing is free outside the grown rooms.
  EXPECT_FALSE(grid.isFree({4.05, 4.5}));
  EXPECT_FALSE(grid.isFree({100.0, 0.0}));
}

TEST(Navigability, MeshTrianglesBlockByTheirBoundingBox) {
  Scene s;
  SceneObject o = Object(SemanticClass::kOtherFurniture, 1);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}, {5, 5, 2}, {6, 5, 2}, {5, 6, 2}};
  mesh->triangles = {{0, 1, 2}, {3, 4, 5}};  // the second floats above the robot
  Part p;
  p.shape = ShapeType::kMesh;
  p.mesh = mesh;
  o.parts.push_back(p);
  s.objects.push_back(o);
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.1);  // no rooms: the bounds are the floor
  EXPECT_FALSE(grid.isFree({0.9, 0.9}));  // in the triangle's bounding box, not in the triangle
  EXPECT_TRUE(grid.isFree({3.0, 3.0}));
  EXPECT_TRUE(grid.isFree({5.3, 5.3}));
  EXPECT_GT(grid.width, 110);
}

TEST(Navigability, StartOnAnObstacleReachesNothing) {
  Scene s = TwoRooms(true);
  s.start_pose = {4.05, 0.5, 0.0};  // inside the wall
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2);
  EXPECT_EQ(UnreachableRooms(s, grid), std::vector<int>({0, 1}));
}

TEST(Navigability, GridIsAlignedToTheCellSize) {
  const Scene s = TwoRooms(true);
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2, 1.2, 0.1);
  EXPECT_DOUBLE_EQ(grid.cell_size_m, 0.1);
  EXPECT_NEAR(grid.origin_m.x(), -0.1, 1e-9);  // the outer wall faces
  EXPECT_NEAR(grid.origin_m.y(), -0.1, 1e-9);
  int ix, iy;
  ASSERT_TRUE(grid.cellOf({0.05, 0.05}, &ix, &iy));
  EXPECT_EQ(ix, 1);
  EXPECT_EQ(iy, 1);
  EXPECT_NEAR(grid.cellCentre(ix, iy).x(), 0.05, 1e-9);
  EXPECT_FALSE(grid.cellOf({-5.0, 0.0}, &ix, &iy));
  EXPECT_EQ(grid.free.size(), static_cast<std::size_t>(grid.width) * grid.height);
  // Bad data gives an empty grid, not a crash.
  const FreeSpaceGrid bad = BuildFreeSpaceGrid(s, 0.2, 1.2, 0.0);
  EXPECT_EQ(bad.width, 0);
  EXPECT_FALSE(bad.isFree({1.0, 1.0}));
}

}  // namespace
}  // namespace asu::sim
