// Collision of the ODE robot with static scene geometry of every shape, and the collision events.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <memory>
#include <string>

#include "asu_sim/robot_physics.h"

namespace asu::sim {
namespace {

Part BoxPart(const Vector3d& centre_m, const Vector3d& size_m, double yaw_rad = 0.0) {
  Part part;
  part.shape = ShapeType::kBox;
  part.T_map_part = MakeIsometryRpy(centre_m, 0.0, 0.0, yaw_rad);
  part.size_m = size_m;
  return part;
}

// An axis-aligned box of the given size as a triangle mesh in its part frame.
std::shared_ptr<TriangleMesh> BoxMesh(const Vector3d& size_m) {
  auto mesh = std::make_shared<TriangleMesh>();
  const Eigen::Vector3f h = (0.5 * size_m).cast<float>();
  for (int i = 0; i < 8; ++i) {
    mesh->vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                (i & 4) ? h.z() : -h.z());
  }
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) mesh->triangles.emplace_back(f[0], f[1], f[2]);
  return mesh;
}

SceneObject Object(InstanceId id, SemanticClass cls, const std::string& name, Part part) {
  SceneObject object;
  object.instance_id = id;
  object.class_id = ToId(cls);
  object.name = name;
  object.parts.push_back(std::move(part));
  return object;
}

// A 0.2 m thick wall whose near face is at x = 1 m, across the robot's way.
SceneObject Wall(InstanceId id) {
  return Object(id, SemanticClass::kWall, "wall_" + std::to_string(id),
                BoxPart(Vector3d(1.1, 0.0, 1.3), Vector3d(0.2, 4.0, 2.6)));
}

// Counts ODE's solver messages while alive (they would otherwise only go to stderr): a robot
// stalled against touching objects must not drive the LCP solver into degenerate pivots.
class OdeMessageCounter {
 public:
  OdeMessageCounter() {
    count_ = 0;
    dSetMessageHandler(&OdeMessageCounter::Count);
  }
  ~OdeMessageCounter() { dSetMessageHandler(nullptr); }
  int count() const { return count_; }

 private:
  static void Count(int, const char*, va_list) { ++count_; }
  static inline int count_ = 0;
};

struct DriveResult {
  double max_x_m = -1e9;
  double final_x_m = 0.0;
};

// Drives forward at full speed for duration_s from the origin, tracking the furthest x reached.
DriveResult DriveForward(RobotPhysics* robot, double duration_s) {
  DriveResult result;
  robot->setCommand(0.3, 0.0);
  const int steps = static_cast<int>(std::lround(duration_s / 0.005));
  for (int i = 0; i < steps; ++i) {
    robot->step(0.005);
    result.max_x_m = std::max(result.max_x_m, robot->pose().x_m);
  }
  result.final_x_m = robot->pose().x_m;
  return result;
}

TEST(RobotCollisionTest, WallStopsTheRobotAndCountsOneCollision) {
  Scene scene;
  scene.objects.push_back(Wall(7));
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  ASSERT_EQ(robot.numStaticGeoms(), 1u);
  // The chassis (radius 0.2) touches the wall when base_link is at x = 0.8.
  const DriveResult drive = DriveForward(&robot, 8.0);
  EXPECT_LT(drive.max_x_m, 0.8 + 0.003);
  EXPECT_NEAR(drive.final_x_m, 0.8, 0.003);
  EXPECT_NEAR(robot.pose().y_m, 0.0, 0.005);
  EXPECT_NEAR(robot.pose().yaw_rad, 0.0, 0.01);
  EXPECT_LT(robot.linearVelocityMps().norm(), 0.01);
  EXPECT_EQ(robot.totalCollisions(), 1u);
  const std::vector<CollisionEvent> events = robot.takeNewCollisions();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].instance_id, 7);
  EXPECT_EQ(events[0].class_id, ToId(SemanticClass::kWall));
  EXPECT_EQ(events[0].object_name, "wall_7");
  EXPECT_NEAR(events[0].position_map_m.x(), 1.0, 0.005);
  // 0.8 m at 0.3 m/s plus about half the 0.1 s spin-up.
  EXPECT_NEAR(events[0].time_s, 0.8 / 0.3 + 0.05, 0.03);
  EXPECT_TRUE(robot.takeNewCollisions().empty());
}

TEST(RobotCollisionTest, BackingOffAndHittingAgainIsASecondCollision) {
  Scene scene;
  scene.objects.push_back(Wall(3));
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  const OdeMessageCounter ode_messages;
  DriveForward(&robot, 4.0);
  ASSERT_EQ(robot.totalCollisions(), 1u);
  robot.setCommand(-0.3, 0.0);
  for (int i = 0; i < 200; ++i) robot.step(0.005);
  EXPECT_NEAR(robot.pose().x_m, 0.8 - 0.3 + 0.015, 0.02);
  DriveForward(&robot, 4.0);
  EXPECT_EQ(robot.totalCollisions(), 2u);
  EXPECT_EQ(robot.takeNewCollisions().size(), 2u);
  EXPECT_EQ(ode_messages.count(), 0);
  // reset clears the count.
  robot.reset(Pose2d{});
  EXPECT_EQ(robot.totalCollisions(), 0u);
}

// Runs the robot into a mesh object of class cabinet placed so its surface is at x = 1 m.
void ExpectMeshStopsTheRobot(std::shared_ptr<TriangleMesh> mesh, const Vector3d& centre_m) {
  Part part;
  part.shape = ShapeType::kMesh;
  part.mesh = std::move(mesh);
  part.T_map_part = MakeIsometryRpy(centre_m, 0.0, 0.0, 0.0);
  Scene scene;
  scene.objects.push_back(Object(12, SemanticClass::kCabinet, "cabinet_12", part));
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  const DriveResult drive = DriveForward(&robot, 8.0);
  EXPECT_LT(drive.max_x_m, 0.8 + 0.005);
  EXPECT_NEAR(drive.final_x_m, 0.8, 0.005);
  ASSERT_EQ(robot.totalCollisions(), 1u);
  const std::vector<CollisionEvent> events = robot.takeNewCollisions();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].instance_id, 12);
  EXPECT_EQ(events[0].class_id, ToId(SemanticClass::kCabinet));
}

TEST(RobotCollisionTest, MeshObjectStopsTheRobot) {
  ExpectMeshStopsTheRobot(BoxMesh(Vector3d(0.2, 4.0, 2.6)), Vector3d(1.1, 0.0, 1.3));
}

TEST(RobotCollisionTest, MeshCollisionIsTwoSided) {
  {
    SCOPED_TRACE("box wound inwards");
    std::shared_ptr<TriangleMesh> inward = BoxMesh(Vector3d(0.2, 4.0, 2.6));
    for (Eigen::Vector3i& t : inward->triangles) std::swap(t[1], t[2]);
    ExpectMeshStopsTheRobot(inward, Vector3d(1.1, 0.0, 1.3));
  }
  // A single open quad in the plane x = 1, in either winding.
  for (bool flip : {false, true}) {
    SCOPED_TRACE(flip ? "quad facing +x" : "quad facing -x");
    auto quad = std::make_shared<TriangleMesh>();
    quad->vertices = {
        {0.0f, -2.0f, -1.3f}, {0.0f, 2.0f, -1.3f}, {0.0f, 2.0f, 1.3f}, {0.0f, -2.0f, 1.3f}};
    quad->triangles = {{0, 1, 2}, {0, 2, 3}};
    if (flip) {
      for (Eigen::Vector3i& t : quad->triangles) std::swap(t[1], t[2]);
    }
    ExpectMeshStopsTheRobot(quad, Vector3d(1.0, 0.0, 1.3));
  }
}

TEST(RobotCollisionTest, CylinderSphereAndRotatedBoxStopTheRobot) {
  // Each obstacle's surface facing the robot is at x = 1.2 m at the chassis' height.
  Part cylinder;
  cylinder.shape = ShapeType::kCylinder;
  cylinder.size_m = Vector3d(0.3, 0.3, 1.0);
  cylinder.T_map_part = MakeIsometryRpy(Vector3d(1.5, 0.0, 0.5), 0.0, 0.0, 0.0);
  Part sphere;
  sphere.shape = ShapeType::kSphere;
  sphere.size_m = Vector3d::Constant(0.5);
  sphere.T_map_part = MakeIsometryRpy(Vector3d(1.7, 0.0, 0.25), 0.0, 0.0, 0.0);
  // A cube turned 45 degrees presents its edge at x = 1.2 + half its diagonal.
  const double half_diagonal_m = 0.3 * std::sqrt(2.0);
  Part rotated =
      BoxPart(Vector3d(1.2 + half_diagonal_m, 0.0, 0.3), Vector3d(0.6, 0.6, 0.6), M_PI / 4.0);
  for (const Part& part : {cylinder, sphere, rotated}) {
    SCOPED_TRACE(ShapeName(part.shape));
    Scene scene;
    scene.objects.push_back(Object(4, SemanticClass::kChair, "chair_4", part));
    RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
    const DriveResult drive = DriveForward(&robot, 8.0);
    EXPECT_LT(drive.max_x_m, 1.0 + 0.005);
    EXPECT_GT(drive.final_x_m, 0.9);
    EXPECT_EQ(robot.totalCollisions(), 1u);
  }
}

TEST(RobotCollisionTest, FloorAndCeilingObjectsAreNoObstacles) {
  Scene scene;
  // A floor slab the robot stands in and a ceiling it could never reach: both left out.
  scene.objects.push_back(Object(1, SemanticClass::kFloor, "floor",
                                 BoxPart(Vector3d(0.0, 0.0, -0.02), Vector3d(10.0, 10.0, 0.1))));
  scene.objects.push_back(Object(2, SemanticClass::kCeiling, "ceiling",
                                 BoxPart(Vector3d(0.0, 0.0, 2.65), Vector3d(10.0, 10.0, 0.1))));
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  EXPECT_EQ(robot.numStaticGeoms(), 0u);
  const DriveResult drive = DriveForward(&robot, 2.0);
  EXPECT_NEAR(drive.final_x_m, 0.6, 0.03);
  EXPECT_EQ(robot.totalCollisions(), 0u);
}

TEST(RobotCollisionTest, TwoObjectsTouchedAreTwoCollisions) {
  Scene scene;
  // Two wall pieces overlapping by 0.1 m right ahead: the chassis meets both at once.
  scene.objects.push_back(Object(5, SemanticClass::kWall, "left",
                                 BoxPart(Vector3d(1.1, 0.95, 1.3), Vector3d(0.2, 2.0, 2.6))));
  scene.objects.push_back(Object(6, SemanticClass::kDoor, "right",
                                 BoxPart(Vector3d(1.1, -0.95, 1.3), Vector3d(0.2, 2.0, 2.6))));
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  const OdeMessageCounter ode_messages;
  DriveForward(&robot, 5.0);
  EXPECT_EQ(ode_messages.count(), 0);
  EXPECT_EQ(robot.totalCollisions(), 2u);
  std::vector<CollisionEvent> events = robot.takeNewCollisions();
  ASSERT_EQ(events.size(), 2u);
  std::sort(events.begin(), events.end(), [](const CollisionEvent& a, const CollisionEvent& b) {
    return a.instance_id < b.instance_id;
  });
  EXPECT_EQ(events[0].instance_id, 5);
  EXPECT_EQ(events[1].instance_id, 6);
  EXPECT_EQ(events[1].class_id, ToId(SemanticClass::kDoor));
}

TEST(RobotCollisionTest, UnusablePartsAreSkippedAndTheRestStillCollides) {
  SceneObject object = Wall(9);
  Part nan_pose = BoxPart(Vector3d(3.0, 0.0, 0.5), Vector3d(1.0, 1.0, 1.0));
  nan_pose.T_map_part.translation().x() = std::nan("");
  Part negative = BoxPart(Vector3d(3.0, 0.0, 0.5), Vector3d(-1.0, 1.0, 1.0));
  Part bad_mesh;
  bad_mesh.shape = ShapeType::kMesh;
  bad_mesh.mesh = BoxMesh(Vector3d(1.0, 1.0, 1.0));
  std::const_pointer_cast<TriangleMesh>(bad_mesh.mesh)->triangles[3] = Eigen::Vector3i(0, 1, 99);
  Part no_mesh;
  no_mesh.shape = ShapeType::kMesh;
  object.parts.push_back(nan_pose);
  object.parts.push_back(negative);
  object.parts.push_back(bad_mesh);
  object.parts.push_back(no_mesh);
  Scene scene;
  scene.objects.push_back(object);
  RobotPhysics robot(scene, RobotConfig{}, Pose2d{});
  EXPECT_EQ(robot.numStaticGeoms(), 1u);
  EXPECT_EQ(robot.numSkippedParts(), 4u);
  const DriveResult drive = DriveForward(&robot, 5.0);
  EXPECT_LT(drive.max_x_m, 0.8 + 0.003);
  EXPECT_EQ(robot.totalCollisions(), 1u);
}

}  // namespace
}  // namespace asu::sim
