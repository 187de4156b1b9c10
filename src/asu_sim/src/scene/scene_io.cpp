#include "asu_sim/scene_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace asu::sim {
namespace {

// A parse error that carries the YAML position and the field path.
struct FieldError : std::runtime_error {
  FieldError(const YAML::Node& node, const std::string& field, const std::string& what)
      : std::runtime_error(Describe(node, field, what)) {}
  static std::string Describe(const YAML::Node& node, const std::string& field,
                              const std::string& what) {
    std::ostringstream s;
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) s << "line " << m.line + 1 << ": ";
    s << "field '" << field << "': " << what;
    return s.str();
  }
};

YAML::Node Require(const YAML::Node& parent, const char* key, const std::string& path) {
  const YAML::Node n = parent[key];
  if (!n) throw FieldError(parent, path + key, "missing");
  return n;
}

double ReadNumber(const YAML::Node& n, const std::string& field) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw FieldError(n, field, "expected a finite number");
  }
  return v;
}

Eigen::VectorXd ReadVector(const YAML::Node& n, const std::string& field, int size) {
  if (!n.IsSequence() || static_cast<int>(n.size()) != size) {
    throw FieldError(n, field, "expected a list of " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = ReadNumber(n[i], field + "[" + std::to_string(i) + "]");
  return v;
}

template <typename T>
T ReadInt(const YAML::Node& n, const std::string& field, long long lo, long long hi) {
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < lo || v > hi) {
    throw FieldError(n, field, "expected an integer in [" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "]");
  }
  return static_cast<T>(v);
}

std::shared_ptr<const TriangleMesh> ReadMesh(const YAML::Node& part, const std::string& path) {
  auto mesh = std::make_shared<TriangleMesh>();
  const YAML::Node verts = Require(part, "vertices_m", path);
  const YAML::Node tris = Require(part, "triangles", path);
  if (!verts.IsSequence() || verts.size() % 3 != 0) {
    throw FieldError(verts, path + "vertices_m", "expected a flat list of x y z triples");
  }
  if (!tris.IsSequence() || tris.size() % 3 != 0) {
    throw FieldError(tris, path + "triangles", "expected a flat list of index triples");
  }
  for (std::size_t i = 0; i < verts.size(); i += 3) {
    mesh->vertices.emplace_back(ReadNumber(verts[i], path + "vertices_m"),
                                ReadNumber(verts[i + 1], path + "vertices_m"),
                                ReadNumber(verts[i + 2], path + "vertices_m"));
  }
  const long long n = static_cast<long long>(mesh->vertices.size());
  for (std::size_t i = 0; i < tris.size(); i += 3) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) t[k] = ReadInt<int>(tris[i + k], path + "triangles", 0, n - 1);
    mesh->triangles.push_back(t);
  }
  return mesh;
}

constexpr const char* kPatternNames[] = {"none", "stripes", "checker", "noise"};

// Optional: files without a texture (older ones, loaded worlds) read as TexturePattern::kNone.
Texture ReadTexture(const YAML::Node& node, const std::string& path) {
  Texture tex;
  const YAML::Node pattern = Require(node, "pattern", path);
  int k = 0;
  while (k < 4 && (!pattern.IsScalar() || pattern.as<std::string>() != kPatternNames[k])) ++k;
  if (k == 4) throw FieldError(pattern, path + "pattern", "expected none, stripes, checker or noise");
  tex.pattern = static_cast<TexturePattern>(k);
  tex.scale_m = ReadNumber(Require(node, "scale_m", path), path + "scale_m");
  if (!(tex.scale_m > 0.0)) throw FieldError(node["scale_m"], path + "scale_m", "must be > 0");
  tex.axis = ReadInt<int>(Require(node, "axis", path), path + "axis", 0, 2);
  const YAML::Node rgb2 = Require(node, "rgb2", path);
  if (!rgb2.IsSequence() || rgb2.size() != 3) throw FieldError(rgb2, path + "rgb2", "expected [r, g, b]");
  for (int i = 0; i < 3; ++i) tex.rgb2[i] = ReadInt<std::uint8_t>(rgb2[i], path + "rgb2", 0, 255);
  return tex;
}

Part ReadPart(const YAML::Node& node, const std::string& path) {
  Part part;
  const YAML::Node shape = Require(node, "shape", path);
  if (!shape.IsScalar() || !ShapeFromName(shape.as<std::string>(), &part.shape)) {
    throw FieldError(shape, path + "shape", "expected box, cylinder, sphere or mesh");
  }
  const Eigen::VectorXd t = ReadVector(Require(node, "position_m", path), path + "position_m", 3);
  const Eigen::VectorXd q = ReadVector(Require(node, "rotation_xyzw", path), path + "rotation_xyzw", 4);
  if (q.norm() < 1e-9) throw FieldError(node["rotation_xyzw"], path + "rotation_xyzw", "zero quaternion");
  part.T_map_part = MakeIsometry(Vector3d(t[0], t[1], t[2]), Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
  if (part.shape == ShapeType::kMesh) {
    part.mesh = ReadMesh(node, path);
  } else {
    const Eigen::VectorXd s = ReadVector(Require(node, "size_m", path), path + "size_m", 3);
    if ((s.array() <= 0.0).any()) throw FieldError(node["size_m"], path + "size_m", "sizes must be > 0");
    part.size_m = s.head<3>();
  }
  const YAML::Node rgb = Require(node, "rgb", path);
  if (!rgb.IsSequence() || rgb.size() != 3) throw FieldError(rgb, path + "rgb", "expected [r, g, b]");
  for (int i = 0; i < 3; ++i) part.rgb[i] = ReadInt<std::uint8_t>(rgb[i], path + "rgb", 0, 255);
  if (const YAML::Node tex = node["texture"]) part.texture = ReadTexture(tex, path + "texture.");
  return part;
}

void ReadScene(const YAML::Node& root, Scene* scene) {
  if (!root.IsMap()) throw FieldError(root, "(document)", "expected a mapping");
  const int version = ReadInt<int>(Require(root, "asu_scene_version", ""), "asu_scene_version", 0, 1 << 20);
  if (version != kSceneFileVersion) {
    throw FieldError(root["asu_scene_version"], "asu_scene_version",
                     "unsupported version " + std::to_string(version) + " (this build reads " +
                         std::to_string(kSceneFileVersion) + ")");
  }
  Scene s;
  s.name = root["name"] ? root["name"].as<std::string>() : std::string();
  s.source = root["source"] ? root["source"].as<std::string>() : std::string();
  if (root["seed"]) s.seed = ReadInt<std::uint32_t>(root["seed"], "seed", 0, 0xffffffffLL);
  s.wall_height_m = ReadNumber(Require(root, "wall_height_m", ""), "wall_height_m");
  s.floor_area_m2 = ReadNumber(Require(root, "floor_area_m2", ""), "floor_area_m2");
  const YAML::Node start = Require(root, "start_pose", "");
  s.start_pose.x_m = ReadNumber(Require(start, "x_m", "start_pose."), "start_pose.x_m");
  s.start_pose.y_m = ReadNumber(Require(start, "y_m", "start_pose."), "start_pose.y_m");
  s.start_pose.yaw_rad = ReadNumber(Require(start, "yaw_rad", "start_pose."), "start_pose.yaw_rad");
  if (const YAML::Node rooms = root["rooms"]) {
    if (!rooms.IsSequence()) throw FieldError(rooms, "rooms", "expected a list");
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      const std::string path = "rooms[" + std::to_string(i) + "].";
      Room r;
      r.name = rooms[i]["name"] ? rooms[i]["name"].as<std::string>() : std::string();
      r.min_m = ReadVector(Require(rooms[i], "min_m", path), path + "min_m", 2);
      r.max_m = ReadVector(Require(rooms[i], "max_m", path), path + "max_m", 2);
      if ((r.max_m.array() <= r.min_m.array()).any()) throw FieldError(rooms[i], path + "max_m", "must exceed min_m");
      s.rooms.push_back(r);
    }
  }
  const YAML::Node objects = Require(root, "objects", "");
  if (!objects.IsSequence()) throw FieldError(objects, "objects", "expected a list");
  std::set<InstanceId> ids;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "].";
    const YAML::Node o = objects[i];
    SceneObject obj;
    obj.instance_id = ReadInt<InstanceId>(Require(o, "instance_id", path), path + "instance_id", 1, 65535);
    if (!ids.insert(obj.instance_id).second) throw FieldError(o["instance_id"], path + "instance_id", "duplicate id");
    const YAML::Node cls = Require(o, "class", path);
    if (!cls.IsScalar() || !ClassIdFromName(cls.as<std::string>(), &obj.class_id)) {
      throw FieldError(cls, path + "class", "unknown class (see the asu_core class catalog)");
    }
    obj.name = o["name"] ? o["name"].as<std::string>() : std::string();
    const YAML::Node parts = Require(o, "parts", path);
    if (!parts.IsSequence()) throw FieldError(parts, path + "parts", "expected a list");
    for (std::size_t k = 0; k < parts.size(); ++k) {
      obj.parts.push_back(ReadPart(parts[k], path + "parts[" + std::to_string(k) + "]."));
    }
    s.objects.push_back(std::move(obj));
  }
  *scene = std::move(s);
}

void EmitList(YAML::Emitter& out, const char* key, std::initializer_list<double> values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

void EmitPart(YAML::Emitter& out, const Part& p) {
  out << YAML::BeginMap << YAML::Key << "shape" << YAML::Value << ShapeName(p.shape);
  const Vector3d t = p.T_map_part.translation();
  const Eigen::Quaterniond q(p.T_map_part.linear());
  EmitList(out, "position_m", {t.x(), t.y(), t.z()});
  EmitList(out, "rotation_xyzw", {q.x(), q.y(), q.z(), q.w()});
  if (p.shape == ShapeType::kMesh) {
    out << YAML::Key << "vertices_m" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    if (p.mesh) {
      for (const Eigen::Vector3f& v : p.mesh->vertices) out << v.x() << v.y() << v.z();
    }
    out << YAML::EndSeq << YAML::Key << "triangles" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    if (p.mesh) {
      for (const Eigen::Vector3i& tri : p.mesh->triangles) out << tri[0] << tri[1] << tri[2];
    }
    out << YAML::EndSeq;
  } else {
    EmitList(out, "size_m", {p.size_m.x(), p.size_m.y(), p.size_m.z()});
  }
  out << YAML::Key << "rgb" << YAML::Value << YAML::Flow << YAML::BeginSeq << int(p.rgb[0])
      << int(p.rgb[1]) << int(p.rgb[2]) << YAML::EndSeq;
  if (p.texture.pattern != TexturePattern::kNone) {
    const Texture& tex = p.texture;
    out << YAML::Key << "texture" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "pattern" << YAML::Value << kPatternNames[static_cast<int>(tex.pattern)];
    out << YAML::Key << "scale_m" << YAML::Value << tex.scale_m;
    out << YAML::Key << "axis" << YAML::Value << tex.axis;
    out << YAML::Key << "rgb2" << YAML::Value << YAML::Flow << YAML::BeginSeq << int(tex.rgb2[0])
        << int(tex.rgb2[1]) << int(tex.rgb2[2]) << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

Status SaveScene(const Scene& scene, const std::string& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out.SetFloatPrecision(9);
  out << YAML::BeginMap;
  out << YAML::Key << "asu_scene_version" << YAML::Value << kSceneFileVersion;
  out << YAML::Key << "name" << YAML::Value << scene.name;
  out << YAML::Key << "source" << YAML::Value << scene.source;
  out << YAML::Key << "seed" << YAML::Value << scene.seed;
  out << YAML::Key << "wall_height_m" << YAML::Value << scene.wall_height_m;
  out << YAML::Key << "floor_area_m2" << YAML::Value << scene.floor_area_m2;
  out << YAML::Key << "start_pose" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x_m"
      << YAML::Value << scene.start_pose.x_m << YAML::Key << "y_m" << YAML::Value << scene.start_pose.y_m
      << YAML::Key << "yaw_rad" << YAML::Value << scene.start_pose.yaw_rad << YAML::EndMap;
  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const Room& r : scene.rooms) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name;
    EmitList(out, "min_m", {r.min_m.x(), r.min_m.y()});
    EmitList(out, "max_m", {r.max_m.x(), r.max_m.y()});
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const SceneObject& o : scene.objects) {
    out << YAML::BeginMap << YAML::Key << "instance_id" << YAML::Value << o.instance_id;
    out << YAML::Key << "class" << YAML::Value << ClassName(o.class_id);
    out << YAML::Key << "name" << YAML::Value << o.name;
    out << YAML::Key << "parts" << YAML::Value << YAML::BeginSeq;
    for (const Part& p : o.parts) EmitPart(out, p);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good()) return Status::Error(path + ": cannot encode scene: " + out.GetLastError());
  std::ofstream file(path);
  if (!file) return Status::Error(path + ": cannot open for writing");
  file << "# ASU scene file (schema: docs/formats.md)\n" << out.c_str() << "\n";
  if (!file) return Status::Error(path + ": write failed");
  return Status::Ok();
}

Status LoadScene(const std::string& path, Scene* scene) {
  std::ifstream file(path);
  if (!file) return Status::Error(path + ": cannot open scene file");
  try {
    Scene s;
    ReadScene(YAML::Load(file), &s);
    if (s.source.empty()) s.source = path;
    *scene = std::move(s);
  } catch (const YAML::Exception& e) {
    return Status::Error(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const std::exception& e) {
    return Status::Error(path + ": " + e.what());
  }
  return Status::Ok();
}

}  // namespace asu::sim
