// Library models: tessellation, decimation to the triangle cap, the heading rule and the scale
// range (see model_library.h).
#include "asu_sim/model_library.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "asu_sim/mesh_decimation.h"

namespace asu::sim {

namespace {

constexpr int kRoundSegments = 16;    // tessellation of source cylinders and spheres
constexpr double kMinHeightM = 0.01;  // flatter models are not furniture
constexpr double kUpperBand = 0.6;    // the lean is taken above this fraction of the height
constexpr double kCellGrowth = 1.25;  // decimation cell growth per try
constexpr int kMaxDecimationTries = 40;
constexpr double kLeanEdgeM = 0.05;   // surface pieces for the lean are at most this long
constexpr int kMaxLeanDepth = 14;     // splits per source triangle, at most

struct Piece {
  TriangleMesh mesh;
  Rgb rgb = {{128, 128, 128}};
};

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::size_t Triangles(const std::vector<Piece>& pieces) {
  std::size_t n = 0;
  for (const Piece& p : pieces) n += p.mesh.triangles.size();
  return n;
}

Eigen::AlignedBox3d Bounds(const std::vector<Piece>& pieces) {
  Eigen::AlignedBox3d box;
  for (const Piece& p : pieces) {
    for (const Eigen::Vector3f& v : p.mesh.vertices) box.extend(v.cast<double>());
  }
  return box;
}

// Adds the surface of triangle abc above z_cut to the area-weighted sums, splitting it at the
// midpoint of its longest edge until every piece is small: then the sums measure the surface,
// not how the author happened to triangulate it (a box's big faces lean nowhere).
void AddUpperSurface(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     double z_cut, int depth, Eigen::Vector2d* weighted, double* area) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const double longest = std::max({ab, bc, ca});
  if (longest > kLeanEdgeM * kLeanEdgeM && depth < kMaxLeanDepth) {
    if (longest == ab) {
      const Eigen::Vector3d m = 0.5 * (a + b);
      AddUpperSurface(a, m, c, z_cut, depth + 1, weighted, area);
      AddUpperSurface(m, b, c, z_cut, depth + 1, weighted, area);
    } else if (longest == bc) {
      const Eigen::Vector3d m = 0.5 * (b + c);
      AddUpperSurface(a, b, m, z_cut, depth + 1, weighted, area);
      AddUpperSurface(a, m, c, z_cut, depth + 1, weighted, area);
    } else {
      const Eigen::Vector3d m = 0.5 * (c + a);
      AddUpperSurface(a, b, m, z_cut, depth + 1, weighted, area);
      AddUpperSurface(m, b, c, z_cut, depth + 1, weighted, area);
    }
    return;
  }
  const Eigen::Vector3d centroid = (a + b + c) / 3.0;
  if (centroid.z() <= z_cut) return;
  const double w = 0.5 * (b - a).cross(c - a).norm();
  *weighted += w * centroid.head<2>();
  *area += w;
}

// The area-weighted xy centroid of the surface above z_cut (the box centre when there is none),
// relative to the box centre and divided by its half extents.
Eigen::Vector2d Lean(const std::vector<Piece>& pieces, const Eigen::AlignedBox3d& box) {
  const double z_cut = box.min().z() + kUpperBand * box.sizes().z();
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  double area = 0.0;
  for (const Piece& p : pieces) {
    for (const Eigen::Vector3i& t : p.mesh.triangles) {
      AddUpperSurface(p.mesh.vertices[t[0]].cast<double>(), p.mesh.vertices[t[1]].cast<double>(),
                      p.mesh.vertices[t[2]].cast<double>(), z_cut, 0, &weighted, &area);
    }
  }
  if (!(area > 0.0)) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d half = 0.5 * box.sizes().head<2>().cwiseMax(1e-6);
  return ((weighted / area - box.center().head<2>()).array() / half.array()).matrix();
}

// Quarter turns (counter-clockwise) that bring the model's back to -y.
int QuarterTurns(ClassId class_id, const Eigen::Vector3d& size, const Eigen::Vector2d& lean) {
  // Directions as quarter turns from +x: 0 +x, 1 +y, 2 -x, 3 -y; the turn maps back -> 3.
  auto turns_for_back = [](int back) { return ((3 - back) % 4 + 4) % 4; };
  const bool seating =
      class_id == ToId(SemanticClass::kChair) || class_id == ToId(SemanticClass::kSofa);
  if (seating && lean.cwiseAbs().maxCoeff() >= kMinBackLean) {
    if (std::abs(lean.x()) > std::abs(lean.y())) return turns_for_back(lean.x() > 0 ? 0 : 2);
    return turns_for_back(lean.y() > 0 ? 1 : 3);
  }
  if (size.x() >= size.y()) return turns_for_back(lean.y() >= kMinBackLean ? 1 : 3);
  return turns_for_back(lean.x() >= kMinBackLean ? 0 : 2);
}

Eigen::Vector3f Turn(const Eigen::Vector3f& v, int quarter_turns) {
  switch (quarter_turns) {
    case 1: return {-v.y(), v.x(), v.z()};
    case 2: return {-v.x(), -v.y(), v.z()};
    case 3: return {v.y(), -v.x(), v.z()};
    default: return v;
  }
}

}  // namespace

Status LibraryModelOptions::validate() const {
  if (max_triangles < 12) {
    return Status::Error("LibraryModelOptions.max_triangles must be >= 12 (got " +
                         std::to_string(max_triangles) + ")");
  }
  if (!(decimation_cell_m > 0.0 && decimation_cell_m <= 0.2)) {
    return Status::Error("LibraryModelOptions.decimation_cell_m must be in (0, 0.2] (got " +
                         Num(decimation_cell_m) + ")");
  }
  if (!(scale_spread >= 0.0 && scale_spread <= 0.5)) {
    return Status::Error("LibraryModelOptions.scale_spread must be in [0, 0.5] (got " +
                         Num(scale_spread) + ")");
  }
  return Status::Ok();
}

bool IsFurnitureClass(ClassId class_id) {
  return class_id >= ToId(SemanticClass::kBed) && class_id < kNumClasses;
}

void LibraryHeightRangeM(ClassId class_id, double* lo_m, double* hi_m) {
  double lo = 0.1, hi = 2.4;
  switch (static_cast<SemanticClass>(class_id)) {
    case SemanticClass::kBed: lo = 0.3, hi = 1.4; break;
    case SemanticClass::kChair: lo = 0.4, hi = 1.2; break;  // stools and benches are chairs
    case SemanticClass::kSofa: lo = 0.55, hi = 1.2; break;
    case SemanticClass::kTable: lo = 0.3, hi = 1.1; break;  // coffee to bar tables
    case SemanticClass::kDesk: lo = 0.6, hi = 0.9; break;
    case SemanticClass::kCabinet: lo = 0.4, hi = 2.4; break;
    case SemanticClass::kBookshelf: lo = 0.6, hi = 2.4; break;
    case SemanticClass::kTelevision: lo = 0.25, hi = 1.6; break;
    case SemanticClass::kLamp: lo = 0.25, hi = 2.1; break;
    case SemanticClass::kPlant: lo = 0.2, hi = 2.2; break;
    case SemanticClass::kNightStand: lo = 0.35, hi = 0.8; break;
    default: break;
  }
  *lo_m = lo;
  *hi_m = hi;
}

Status MakeLibraryModel(const std::string& name, ClassId class_id, const std::vector<Part>& parts,
                        const LibraryModelOptions& options, LibraryModel* out) {
  if (Status s = options.validate(); !s.ok()) return s;
  if (!IsFurnitureClass(class_id)) {
    return Status::Error(name + ": class " + ClassName(class_id) + " is not a furniture class");
  }
  // Every part as a welded mesh in the source frame.
  std::vector<Piece> welded;
  std::size_t source_triangles = 0;
  for (const Part& part : parts) {
    std::vector<WorldTriangle> tris;
    AppendWorldTriangles(part, class_id, 0, kRoundSegments, &tris);
    TriangleMesh soup;
    for (const WorldTriangle& t : tris) {
      const int base = static_cast<int>(soup.vertices.size());
      for (const Eigen::Vector3f& v : t.v) {
        if (!v.allFinite()) return Status::Error(name + ": non-finite vertex coordinates");
        soup.vertices.push_back(v);
      }
      soup.triangles.emplace_back(base, base + 1, base + 2);
    }
    source_triangles += tris.size();
    Piece piece;
    piece.mesh = DecimateMesh(soup, 0.0);
    piece.rgb = part.rgb;
    if (!piece.mesh.triangles.empty()) welded.push_back(std::move(piece));
  }
  if (welded.empty()) return Status::Error(name + ": no triangles");

  // Coarser cells until the model fits its cap; each try starts from the welded meshes.
  std::vector<Piece> pieces = welded;
  double cell_m = options.decimation_cell_m;
  for (int i = 0; Triangles(pieces) > options.max_triangles && i < kMaxDecimationTries; ++i) {
    pieces.clear();
    for (const Piece& p : welded) {
      Piece d;
      d.mesh = DecimateMesh(p.mesh, cell_m);
      d.rgb = p.rgb;
      if (!d.mesh.triangles.empty()) pieces.push_back(std::move(d));
    }
    cell_m *= kCellGrowth;
  }
  if (pieces.empty() || Triangles(pieces) > options.max_triangles) {
    return Status::Error(name + ": cannot be decimated to " +
                         std::to_string(options.max_triangles) + " triangles");
  }

  const Eigen::AlignedBox3d box = Bounds(pieces);
  if (!(box.sizes().z() >= kMinHeightM)) {
    return Status::Error(name + ": flatter than " + Num(kMinHeightM) + " m");
  }
  const int turns = QuarterTurns(class_id, box.sizes(), Lean(pieces, box));
  // Turn about the footprint centre, then put that centre at the origin and the bottom at z = 0.
  const Eigen::Vector3f pivot(static_cast<float>(box.center().x()),
                              static_cast<float>(box.center().y()),
                              static_cast<float>(box.min().z()));
  LibraryModel model;
  model.name = name;
  model.class_id = class_id;
  model.source_triangles = source_triangles;
  model.heading_rad = 0.5 * M_PI * (turns == 3 ? -1 : turns);
  for (Piece& p : pieces) {
    for (Eigen::Vector3f& v : p.mesh.vertices) v = Turn(v - pivot, turns);
  }
  const Eigen::AlignedBox3d turned = Bounds(pieces);
  const Eigen::Vector3f shift(static_cast<float>(turned.center().x()),
                              static_cast<float>(turned.center().y()),
                              static_cast<float>(turned.min().z()));
  for (Piece& p : pieces) {
    for (Eigen::Vector3f& v : p.mesh.vertices) v -= shift;
    Part part;
    part.shape = ShapeType::kMesh;
    part.rgb = p.rgb;
    model.triangles += p.mesh.triangles.size();
    part.mesh = std::make_shared<const TriangleMesh>(std::move(p.mesh));
    model.parts.push_back(std::move(part));
  }
  model.size_m = turned.sizes();

  double lo_m, hi_m;
  LibraryHeightRangeM(class_id, &lo_m, &hi_m);
  const double h = model.size_m.z();
  model.min_scale = std::max(1.0 - options.scale_spread, lo_m / h);
  model.max_scale = std::min(1.0 + options.scale_spread, hi_m / h);
  if (model.min_scale > model.max_scale) {  // out of range even at the spread's ends
    model.min_scale = model.max_scale = h > hi_m ? hi_m / h : lo_m / h;
  }
  *out = std::move(model);
  return Status::Ok();
}

std::vector<const LibraryModel*> LibraryModelsOfClass(const ModelLibrary& library,
                                                      ClassId class_id) {
  std::vector<const LibraryModel*> out;
  for (const LibraryModel& m : library.models) {
    if (m.class_id == class_id) out.push_back(&m);
  }
  return out;
}

}  // namespace asu::sim
