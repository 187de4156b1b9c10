#include "asu_sim/scene.h"

#include <cmath>

namespace asu::sim {

const char* ShapeName(ShapeType shape) {
  switch (shape) {
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kSphere: return "sphere";
    case ShapeType::kMesh: return "mesh";
  }
  return "invalid";
}

bool ShapeFromName(const std::string& name, ShapeType* shape) {
  for (ShapeType s : {ShapeType::kBox, ShapeType::kCylinder, ShapeType::kSphere, ShapeType::kMesh}) {
    if (name == ShapeName(s)) {
      *shape = s;
      return true;
    }
  }
  return false;
}

namespace {

// Appends the triangles of a local-frame mesh (vertices, index triples) transformed to the map.
void AppendTransformed(const std::vector<Eigen::Vector3d>& local,
                       const std::vector<Eigen::Vector3i>& tris, const Isometry3d& T_map_part,
                       ClassId class_id, InstanceId instance_id, const Rgb& rgb,
                       std::vector<WorldTriangle>* out) {
  std::vector<Eigen::Vector3f> world(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) world[i] = (T_map_part * local[i]).cast<float>();
  for (const Eigen::Vector3i& t : tris) {
    WorldTriangle w;
    for (int k = 0; k < 3; ++k) w.v[k] = world[t[k]];
    w.class_id = class_id;
    w.instance_id = instance_id;
    w.rgb = rgb;
    out->push_back(w);
  }
}

void BoxMesh(const Vector3d& size_m, std::vector<Eigen::Vector3d>* v,
             std::vector<Eigen::Vector3i>* t) {
  const Vector3d h = 0.5 * size_m;
  for (int i = 0; i < 8; ++i) {
    v->emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face (wound inward; nothing relies on the winding).
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    t->emplace_back(f[0], f[1], f[2]);
    t->emplace_back(f[0], f[2], f[3]);
  }
}

void CylinderMesh(double radius_m, double length_m, int segments, std::vector<Eigen::Vector3d>* v,
                  std::vector<Eigen::Vector3i>* t) {
  const double hz = 0.5 * length_m;
  v->emplace_back(0, 0, -hz);  // 0: bottom centre
  v->emplace_back(0, 0, hz);   // 1: top centre
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    v->emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), -hz);
    v->emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), hz);
  }
  for (int i = 0; i < segments; ++i) {
    const int b0 = 2 + 2 * i, t0 = b0 + 1;
    const int b1 = 2 + 2 * ((i + 1) % segments), t1 = b1 + 1;
    t->emplace_back(b0, b1, t1);
    t->emplace_back(b0, t1, t0);
    t->emplace_back(0, b1, b0);
    t->emplace_back(1, t0, t1);
  }
}

void SphereMesh(double radius_m, int segments, std::vector<Eigen::Vector3d>* v,
                std::vector<Eigen::Vector3i>* t) {
  const int rings = std::max(3, segments / 2);
  for (int r = 0; r <= rings; ++r) {
    const double phi = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double th = 2.0 * M_PI * s / segments;
      v->emplace_back(radius_m * std::sin(phi) * std::cos(th), radius_m * std::sin(phi) * std::sin(th),
                      radius_m * std::cos(phi));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      const int c = a + segments, d = b + segments;
      if (r > 0) t->emplace_back(a, c, b);
      if (r < rings - 1) t->emplace_back(b, c, d);
    }
  }
}

}  // namespace

void AppendWorldTriangles(const Part& part, ClassId class_id, InstanceId instance_id,
                          int round_segments, std::vector<WorldTriangle>* out) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  switch (part.shape) {
    case ShapeType::kBox: BoxMesh(part.size_m, &v, &t); break;
    case ShapeType::kCylinder: CylinderMesh(part.size_m.x(), part.size_m.z(), round_segments, &v, &t); break;
    case ShapeType::kSphere: SphereMesh(part.size_m.x(), round_segments, &v, &t); break;
    case ShapeType::kMesh:
      if (!part.mesh) return;
      v.reserve(part.mesh->vertices.size());
      for (const Eigen::Vector3f& p : part.mesh->vertices) v.push_back(p.cast<double>());
      t = part.mesh->triangles;
      break;
  }
  AppendTransformed(v, t, part.T_map_part, class_id, instance_id, part.rgb, out);
}

std::vector<WorldTriangle> SceneTriangles(const Scene& scene, int round_segments) {
  std::vector<WorldTriangle> out;
  for (const SceneObject& o : scene.objects) {
    for (const Part& p : o.parts) AppendWorldTriangles(p, o.class_id, o.instance_id, round_segments, &out);
  }
  return out;
}

Eigen::AlignedBox3d PartBounds(const Part& part) {
  Eigen::AlignedBox3d box;
  if (part.shape == ShapeType::kMesh) {
    if (!part.mesh) return box;
    for (const Eigen::Vector3f& p : part.mesh->vertices) box.extend(part.T_map_part * p.cast<double>());
    return box;
  }
  Vector3d half = 0.5 * part.size_m;
  if (part.shape != ShapeType::kBox) half = Vector3d(part.size_m.x(), part.size_m.x(), part.size_m.x());
  if (part.shape == ShapeType::kCylinder) half.z() = 0.5 * part.size_m.z();
  for (int i = 0; i < 8; ++i) {
    const Vector3d c((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                     (i & 4) ? half.z() : -half.z());
    box.extend(part.T_map_part * c);
  }
  return box;
}

Eigen::AlignedBox3d Scene::bounds() const {
  Eigen::AlignedBox3d box;
  for (const SceneObject& o : objects) {
    for (const Part& p : o.parts) box.extend(PartBounds(p));
  }
  return box;
}

const SceneObject* Scene::findInstance(InstanceId id) const {
  for (const SceneObject& o : objects) {
    if (o.instance_id == id) return &o;
  }
  return nullptr;
}

std::size_t Scene::numParts() const {
  std::size_t n = 0;
  for (const SceneObject& o : objects) n += o.parts.size();
  return n;
}

}  // namespace asu::sim
