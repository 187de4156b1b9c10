#include "geometry_import.h"

#include <sdf/Box.hh>
#include <sdf/Capsule.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Element.hh>
#include <sdf/Ellipsoid.hh>
#include <sdf/Mesh.hh>
#include <sdf/Plane.hh>
#include <sdf/Sphere.hh>

#include <cmath>
#include <filesystem>
#include <memory>

namespace asu::sim::world {

namespace {

const Rgb kGrey = {{128, 128, 128}};
// Tessellation of ellipsoids, which the scene has no primitive for.
constexpr int kEllipsoidSegments = 16;
// The floor a plane becomes when planes are kept: a slab this thick whose top is the plane.
constexpr double kPlaneThicknessM = 0.01;

Vector3d ToEigen(const ignition::math::Vector3d& v) { return Vector3d(v.X(), v.Y(), v.Z()); }

Part Primitive(ShapeType shape, const Vector3d& size_m, const Isometry3d& T_map_part,
               const std::optional<Rgb>& rgb) {
  Part part;
  part.shape = shape;
  part.size_m = size_m;
  part.T_map_part = T_map_part;
  part.rgb = rgb.value_or(kGrey);
  return part;
}

bool PositiveFinite(const Vector3d& v) { return v.allFinite() && (v.array() > 0.0).all(); }

// What an EMPTY geometry holds, e.g. <polyline>, which sdformat 12 has no DOM type for.
std::string EmptyGeometryKind(const sdf::Geometry& geometry) {
  const sdf::ElementPtr element = geometry.Element();
  if (element) {
    for (sdf::ElementPtr child = element->GetFirstElement(); child;
         child = child->GetNextElement()) {
      if (child->GetName() != "empty") return child->GetName();
    }
  }
  return "empty";
}

GeometryResult Skip(const std::string& reason) {
  GeometryResult r;
  r.kind = GeometryResult::kSkipped;
  r.reason = reason;
  return r;
}

// A plane kept as a thin slab, its top face on the plane, its z along the plane's normal.
GeometryResult PlaneParts(const sdf::Plane& plane, const Isometry3d& T_map_geometry,
                          const std::optional<Rgb>& rgb, std::vector<Part>* parts) {
  const Vector3d normal = ToEigen(plane.Normal()).normalized();
  const Vector3d size(plane.Size().X(), plane.Size().Y(), kPlaneThicknessM);
  if (!normal.allFinite() || !PositiveFinite(size)) {
    return Skip("plane with an invalid size or normal");
  }
  Isometry3d T_geometry_slab = Isometry3d::Identity();
  T_geometry_slab.linear() =
      Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), normal).toRotationMatrix();
  T_geometry_slab.translation() = -0.5 * kPlaneThicknessM * normal;
  parts->push_back(Primitive(ShapeType::kBox, size, T_map_geometry * T_geometry_slab, rgb));
  return {};
}

GeometryResult EllipsoidParts(const Vector3d& radii_m, const Isometry3d& T_map_geometry,
                              const std::optional<Rgb>& rgb, std::vector<Part>* parts) {
  // A unit sphere tessellated by the scene's own code, then stretched to the radii.
  const Part unit = Primitive(ShapeType::kSphere, Vector3d::Ones(), Isometry3d::Identity(), rgb);
  std::vector<WorldTriangle> triangles;
  AppendWorldTriangles(unit, 0, 0, kEllipsoidSegments, &triangles);
  auto mesh = std::make_shared<TriangleMesh>();
  const Eigen::Vector3f radii = radii_m.cast<float>();
  for (const WorldTriangle& t : triangles) {
    const int base = static_cast<int>(mesh->vertices.size());
    for (const Eigen::Vector3f& v : t.v) mesh->vertices.push_back(v.cwiseProduct(radii));
    mesh->triangles.emplace_back(base, base + 1, base + 2);
  }
  Part part = Primitive(ShapeType::kMesh, Vector3d::Ones(), T_map_geometry, rgb);
  part.mesh = std::move(mesh);
  parts->push_back(std::move(part));
  return {};
}

GeometryResult MeshParts(const sdf::Mesh& mesh, const Isometry3d& T_map_geometry,
                         const std::optional<Rgb>& rgb, const GeometryContext& context,
                         std::vector<Part>* parts) {
  GeometryResult result;
  const ResolvedFile file = ResolveMeshUri(*context.paths, mesh.Uri(), mesh.FilePath());
  if (file.path.empty()) {
    result.kind = GeometryResult::kMeshMissing;
    result.mesh_path = mesh.Uri();
    result.reason = "mesh " + mesh.Uri() + " missing";
    return result;
  }
  result.mesh_path = file.path;
  std::error_code ec;
  if (std::filesystem::file_size(file.path, ec) == 0 && !ec) {
    result.kind = GeometryResult::kMeshBad;
    result.reason = "mesh " + file.path + " is an empty file";
    return result;
  }
  if (file.case_mismatch) {
    result.note = "mesh " + mesh.Uri() + " found only as " + file.path + " (letter case differs)";
  }
  MeshRequest request;
  request.path = file.path;
  request.scale = ToEigen(mesh.Scale());
  request.submesh = mesh.Submesh();
  request.center_submesh = mesh.CenterSubmesh();
  if (!request.scale.allFinite() || request.scale.cwiseAbs().minCoeff() <= 0.0) {
    result.kind = GeometryResult::kMeshBad;
    result.reason = "mesh " + file.path + " has a degenerate <scale>";
    return result;
  }
  const std::vector<MeshGroup>* groups = nullptr;
  const Status status = context.meshes->load(request, &groups);
  if (!status) {
    result.kind = GeometryResult::kMeshBad;
    result.reason = "mesh " + file.path + " " + status.message();
    return result;
  }
  for (const MeshGroup& group : *groups) {
    Part part = Primitive(ShapeType::kMesh, Vector3d::Ones(), T_map_geometry, rgb);
    if (!rgb && group.has_rgb) part.rgb = group.rgb;
    part.mesh = group.mesh;
    parts->push_back(std::move(part));
  }
  return result;
}

}  // namespace

GeometryResult AppendGeometryParts(const sdf::Geometry& geometry, const Isometry3d& T_map_geometry,
                                   const std::optional<Rgb>& rgb, const GeometryContext& context,
                                   std::vector<Part>* parts) {
  switch (geometry.Type()) {
    case sdf::GeometryType::BOX: {
      const Vector3d size = ToEigen(geometry.BoxShape()->Size());
      if (!PositiveFinite(size)) return Skip("box with a non-positive size");
      parts->push_back(Primitive(ShapeType::kBox, size, T_map_geometry, rgb));
      return {};
    }
    case sdf::GeometryType::CYLINDER: {
      const sdf::Cylinder& c = *geometry.CylinderShape();
      const Vector3d size(c.Radius(), c.Radius(), c.Length());
      if (!PositiveFinite(size)) return Skip("cylinder with a non-positive size");
      parts->push_back(Primitive(ShapeType::kCylinder, size, T_map_geometry, rgb));
      return {};
    }
    case sdf::GeometryType::SPHERE: {
      const double r = geometry.SphereShape()->Radius();
      if (!(std::isfinite(r) && r > 0.0)) return Skip("sphere with a non-positive radius");
      parts->push_back(Primitive(ShapeType::kSphere, Vector3d::Constant(r), T_map_geometry, rgb));
      return {};
    }
    case sdf::GeometryType::CAPSULE: {
      // Exactly a cylinder with a sphere on each end.
      const sdf::Capsule& c = *geometry.CapsuleShape();
      const double r = c.Radius(), l = c.Length();
      if (!(std::isfinite(r) && std::isfinite(l) && r > 0.0 && l >= 0.0)) {
        return Skip("capsule with a non-positive size");
      }
      if (l > 0.0) {
        parts->push_back(Primitive(ShapeType::kCylinder, Vector3d(r, r, l), T_map_geometry, rgb));
      }
      for (double side : {-0.5, 0.5}) {
        const Isometry3d T_geometry_end(Eigen::Translation3d(0.0, 0.0, side * l));
        parts->push_back(Primitive(ShapeType::kSphere, Vector3d::Constant(r),
                                   T_map_geometry * T_geometry_end, rgb));
      }
      return {};
    }
    case sdf::GeometryType::ELLIPSOID: {
      const Vector3d radii = ToEigen(geometry.EllipsoidShape()->Radii());
      if (!PositiveFinite(radii)) return Skip("ellipsoid with a non-positive radius");
      return EllipsoidParts(radii, T_map_geometry, rgb, parts);
    }
    case sdf::GeometryType::PLANE:
      if (context.skip_planes) return Skip("plane skipped (the simulator has its own floor)");
      return PlaneParts(*geometry.PlaneShape(), T_map_geometry, rgb, parts);
    case sdf::GeometryType::MESH:
      return MeshParts(*geometry.MeshShape(), T_map_geometry, rgb, context, parts);
    case sdf::GeometryType::HEIGHTMAP:
      return Skip("heightmap geometry not supported");
    case sdf::GeometryType::EMPTY:
      return Skip(EmptyGeometryKind(geometry) + " geometry not supported");
  }
  return Skip("unknown geometry type");
}

std::string DescribeGeometry(const sdf::Geometry& geometry) {
  switch (geometry.Type()) {
    case sdf::GeometryType::BOX:
      return "box";
    case sdf::GeometryType::CYLINDER:
      return "cylinder";
    case sdf::GeometryType::SPHERE:
      return "sphere";
    case sdf::GeometryType::CAPSULE:
      return "capsule";
    case sdf::GeometryType::ELLIPSOID:
      return "ellipsoid";
    case sdf::GeometryType::PLANE:
      return "plane";
    case sdf::GeometryType::MESH:
      return "mesh " + geometry.MeshShape()->Uri();
    case sdf::GeometryType::HEIGHTMAP:
      return "heightmap";
    case sdf::GeometryType::EMPTY:
      return EmptyGeometryKind(geometry);
  }
  return "unknown";
}

}  // namespace asu::sim::world
