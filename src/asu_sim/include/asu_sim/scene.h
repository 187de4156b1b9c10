// The scene: what the simulator renders, collides with and takes ground truth from. Everything is
// in the map frame (REP-103, metres), z up, the floor at z = 0. A scene is a list of objects;
// each object has a class (asu_core catalog), a unique instance id and one or more parts, each a
// primitive (box, cylinder, sphere) or a triangle mesh with its own pose and colour.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/transform.h"

namespace asu::sim {

using Rgb = std::array<std::uint8_t, 3>;

// A triangle mesh in its part frame (metres, scale already applied). Triangles list vertex
// indices; winding is not relied upon (rendering and collision are two-sided).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

const char* ShapeName(ShapeType shape);
bool ShapeFromName(const std::string& name, ShapeType* shape);

// A procedural surface pattern, evaluated by the renderer per pixel at the seen surface point in
// the part frame (so it moves with the part), mixing the part's rgb with rgb2. kNone (the
// default) leaves the part its flat colour. Stripes alternate across the part axis `axis`;
// checker and noise (a random mix per cubic cell) use the two part axes that span the face seen.
enum class TexturePattern { kNone, kStripes, kChecker, kNoise };

struct Texture {
  TexturePattern pattern = TexturePattern::kNone;
  double scale_m = 0.1;  // stripe width, checker square side, noise cell side; > 0
  int axis = 0;          // kStripes: 0, 1 or 2
  Rgb rgb2 = {{0, 0, 0}};
};

struct Part {
  ShapeType shape = ShapeType::kBox;
  // Pose of the part's centre in the map frame. Cylinders have their axis along the part's z.
  Isometry3d T_map_part = Isometry3d::Identity();
  // Box: full extents (x, y, z). Cylinder: (radius, radius, length). Sphere: (radius, radius,
  // radius). Mesh: unused (the mesh carries its own geometry).
  Vector3d size_m = Vector3d::Constant(1.0);
  std::shared_ptr<const TriangleMesh> mesh;  // kMesh only
  Rgb rgb = {{128, 128, 128}};
  Texture texture;
};

struct SceneObject {
  InstanceId instance_id = 0;  // unique within a scene, >= 1
  ClassId class_id = 0;        // asu_core class catalog id
  std::string name;            // e.g. "chair_12" or the Gazebo model name
  std::vector<Part> parts;
};

// An axis-aligned room footprint (map frame).
struct Room {
  std::string name;
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  double areaM2() const { return (max_m - min_m).prod(); }
};

struct Scene {
  std::string name;
  std::string source;           // "generated", a file path, or a .world path
  std::uint32_t seed = 0;       // generator seed (0 for loaded worlds)
  double wall_height_m = 2.6;
  double floor_area_m2 = 0.0;   // sum of the room interiors (or the world's floor footprint)
  std::vector<Room> rooms;      // empty for imported worlds without room information
  std::vector<SceneObject> objects;
  Pose2d start_pose;            // a collision-free pose for the robot
  std::vector<std::string> skipped;  // what a loader skipped, and why (for reports)

  Eigen::AlignedBox3d bounds() const;
  const SceneObject* findInstance(InstanceId id) const;
  std::size_t numParts() const;
};

// A triangle in the map frame with the ids and colour of the object it belongs to.
struct WorldTriangle {
  Eigen::Vector3f v[3];
  ClassId class_id = 0;
  InstanceId instance_id = 0;
  Rgb rgb = {{0, 0, 0}};
};

// Tessellates a part into map-frame triangles (cylinders and spheres with the given number of
// segments around the axis) and appends them to out.
void AppendWorldTriangles(const Part& part, ClassId class_id, InstanceId instance_id,
                          int round_segments, std::vector<WorldTriangle>* out);

// Every triangle of the scene.
std::vector<WorldTriangle> SceneTriangles(const Scene& scene, int round_segments = 16);

// The axis-aligned bounds of a part in the map frame.
Eigen::AlignedBox3d PartBounds(const Part& part);

}  // namespace asu::sim
