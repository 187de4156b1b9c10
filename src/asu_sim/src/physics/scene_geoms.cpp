#include "scene_geoms.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace asu::sim::physics {

void EnsureOdeInitialised() {
  static std::once_flag once;
  // Debian's ODE keeps its collision caches process-wide (no per-thread data), so one
  // allocation serves every thread.
  std::call_once(once, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

namespace {

bool IsFinitePose(const Isometry3d& T) {
  return T.matrix().allFinite() &&
         (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-6;
}

void SetGeomPose(dGeomID geom, const Isometry3d& T_map_part) {
  const Vector3d& t = T_map_part.translation();
  dGeomSetPosition(geom, t.x(), t.y(), t.z());
  const Eigen::Matrix3d R = T_map_part.linear();
  dMatrix3 R_ode;  // row-major 3x4, the fourth column unused
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R_ode[i * 4 + j] = R(i, j);
    R_ode[i * 4 + 3] = 0.0;
  }
  dGeomSetRotation(geom, R_ode);
}

// Twice the area of a triangle, squared (m^4), below which it is left out as degenerate.
constexpr float kMinTriangleArea2 = 1e-16f;

bool IsPositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

bool IsSkippedClass(ClassId class_id) {
  // The floor is the plane z = 0 and the robot never reaches the ceiling: neither needs geoms,
  // and a floor slab as a box would hold the robot in permanent "collision".
  return class_id == ToId(SemanticClass::kFloor) || class_id == ToId(SemanticClass::kCeiling);
}

// Quadtree over the scene's footprint: static geoms are sorted into blocks once, so each
// robot query only visits the blocks around the robot instead of every geom.
dSpaceID CreateStaticSpace(const Scene& scene) {
  Eigen::AlignedBox3d bounds;
  for (const SceneObject& object : scene.objects) {
    if (IsSkippedClass(object.class_id)) continue;
    for (const Part& part : object.parts) {
      const Eigen::AlignedBox3d b = PartBounds(part);
      if (!b.isEmpty() && b.min().allFinite() && b.max().allFinite()) bounds.extend(b);
    }
  }
  if (bounds.isEmpty()) bounds = Eigen::AlignedBox3d(Vector3d(-1, -1, 0), Vector3d(1, 1, 1));
  const Vector3d centre = bounds.center();
  // Half extents, with a margin so the robot just outside the scene still falls in the tree.
  const Vector3d half = 0.5 * bounds.sizes() + Vector3d::Constant(1.0);
  dVector3 ode_centre = {centre.x(), centre.y(), centre.z(), 0.0};
  dVector3 ode_extents = {half.x(), half.y(), half.z(), 0.0};
  // Depth 5: leaf blocks about a metre across in a house-sized scene (measured: the query cost
  // hardly changes between depths 4 and 7).
  constexpr int kQuadTreeDepth = 5;
  return dQuadTreeSpaceCreate(nullptr, ode_centre, ode_extents, kQuadTreeDepth);
}

}  // namespace

StaticSceneGeoms::StaticSceneGeoms(const Scene& scene) {
  EnsureOdeInitialised();
  space_ = CreateStaticSpace(scene);
  // The space owns its geoms: destroying it destroys them.
  dSpaceSetCleanup(space_, 1);
  objects_.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    if (IsSkippedClass(object.class_id)) continue;
    objects_.push_back(StaticObjectInfo{i, object.instance_id, object.class_id, object.name});
    StaticObjectInfo* info = &objects_.back();
    for (const Part& part : object.parts) {
      dGeomID geom = createGeom(part);
      if (geom == nullptr) {
        ++num_skipped_parts_;
        continue;
      }
      SetGeomPose(geom, part.T_map_part);
      dGeomSetData(geom, info);
      ++num_geoms_;
    }
  }
}

StaticSceneGeoms::~StaticSceneGeoms() {
  // Destroying the space destroys its geoms (cleanup mode); only then may the mesh data go.
  if (space_ != nullptr) dSpaceDestroy(space_);
  for (const std::unique_ptr<MeshBuffers>& mesh : meshes_) dGeomTriMeshDataDestroy(mesh->data);
}

dGeomID StaticSceneGeoms::createGeom(const Part& part) {
  if (!IsFinitePose(part.T_map_part)) return nullptr;
  const Vector3d& s = part.size_m;
  switch (part.shape) {
    case ShapeType::kBox:
      if (!IsPositiveFinite(s.x()) || !IsPositiveFinite(s.y()) || !IsPositiveFinite(s.z())) {
        return nullptr;
      }
      return dCreateBox(space_, s.x(), s.y(), s.z());
    case ShapeType::kCylinder:
      if (!IsPositiveFinite(s.x()) || !IsPositiveFinite(s.z())) return nullptr;
      return dCreateCylinder(space_, s.x(), s.z());
    case ShapeType::kSphere:
      if (!IsPositiveFinite(s.x())) return nullptr;
      return dCreateSphere(space_, s.x());
    case ShapeType::kMesh: {
      if (part.mesh == nullptr || part.mesh->triangles.empty()) return nullptr;
      const TriangleMesh& mesh = *part.mesh;
      const int num_vertices = static_cast<int>(mesh.vertices.size());
      auto buffers = std::make_unique<MeshBuffers>();
      buffers->vertices.reserve(3 * mesh.vertices.size());
      for (const Eigen::Vector3f& v : mesh.vertices) {
        if (!v.allFinite()) return nullptr;
        for (int k = 0; k < 3; ++k) buffers->vertices.push_back(v[k]);
      }
      // ODE's sphere and cylinder trimesh colliders ignore a triangle seen from behind, and a
      // scene's winding is not to be relied upon: every triangle goes in with both windings, so
      // each side of a surface has a triangle facing it.
      buffers->indices.reserve(6 * mesh.triangles.size());
      for (const Eigen::Vector3i& t : mesh.triangles) {
        if (t.minCoeff() < 0 || t.maxCoeff() >= num_vertices) return nullptr;
        const Eigen::Vector3f normal = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                           .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        if (!(normal.squaredNorm() > kMinTriangleArea2)) continue;  // degenerate: no surface
        for (int k : {0, 1, 2, 0, 2, 1}) {
          buffers->indices.push_back(static_cast<dTriIndex>(t[k]));
        }
      }
      if (buffers->indices.empty()) return nullptr;
      buffers->data = dGeomTriMeshDataCreate();
      dGeomTriMeshDataBuildDouble(buffers->data, buffers->vertices.data(), 3 * sizeof(dReal),
                                  num_vertices, buffers->indices.data(),
                                  static_cast<int>(buffers->indices.size()), 3 * sizeof(dTriIndex));
      dGeomID geom = dCreateTriMesh(space_, buffers->data, nullptr, nullptr, nullptr);
      meshes_.push_back(std::move(buffers));
      return geom;
    }
  }
  return nullptr;
}

}  // namespace asu::sim::physics
