// Free-space rasterisation: every blocking part is drawn into the grid as its footprint dilated by
// the robot radius (the configuration space of a disc robot), visiting only the cells of the
// dilated footprint's bounding box.
#include "asu_sim/navigability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asu::sim {

namespace {

// Beyond this a scene's bounds are treated as bad data rather than allocated.
constexpr double kMaxCells = 4e7;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The cells whose centres lie in [lo, hi], clipped to the grid; false when there are none.
bool CellRange(const FreeSpaceGrid& g, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
               int* x0, int* y0, int* x1, int* y1) {
  const double s = g.cell_size_m;
  *x0 = std::max(0, static_cast<int>(std::ceil((lo.x() - g.origin_m.x()) / s - 0.5)));
  *y0 = std::max(0, static_cast<int>(std::ceil((lo.y() - g.origin_m.y()) / s - 0.5)));
  *x1 = std::min(g.width - 1, static_cast<int>(std::floor((hi.x() - g.origin_m.x()) / s - 0.5)));
  *y1 = std::min(g.height - 1, static_cast<int>(std::floor((hi.y() - g.origin_m.y()) / s - 0.5)));
  return *x0 <= *x1 && *y0 <= *y1;
}

// Clears the free cells within the bounding box [lo, hi] for which near(centre) holds.
template <typename Near>
void MarkWhere(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Near& near,
               FreeSpaceGrid* g) {
  int x0, y0, x1, y1;
  if (!CellRange(*g, lo, hi, &x0, &y0, &x1, &y1)) return;
  for (int iy = y0; iy <= y1; ++iy) {
    std::uint8_t* row = g->free.data() + static_cast<std::size_t>(iy) * g->width;
    for (int ix = x0; ix <= x1; ++ix) {
      if (row[ix] && near(g->cellCentre(ix, iy))) row[ix] = 0;
    }
  }
}

void MarkDisc(const Eigen::Vector2d& c, double radius_m, FreeSpaceGrid* g) {
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
  const double r2 = radius_m * radius_m;
  MarkWhere(
      c - r, c + r, [&](const Eigen::Vector2d& p) { return (p - c).squaredNorm() <= r2; }, g);
}

void MarkRoundedBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double radius_m,
                    FreeSpaceGrid* g) {
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
  const Eigen::Vector2d c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double r2 = radius_m * radius_m;
  MarkWhere(
      lo - r, hi + r,
      [&](const Eigen::Vector2d& p) {
        return ((p - c).cwiseAbs() - half).cwiseMax(0.0).squaredNorm() <= r2;
      },
      g);
}

// Andrew's monotone chain; counter-clockwise, without repeated or collinear points.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = k;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d& p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
      while (k >= start + 2 && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 1e-12) --k;
      hull[k++] = p;
    }
    --k;  // the last point of each chain starts the other
  }
  hull.resize(std::max<std::size_t>(k, 1));
  return hull;
}

double SegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

void MarkPolygon(const std::vector<Eigen::Vector2d>& hull, double radius_m, FreeSpaceGrid* g) {
  Eigen::Vector2d lo = hull[0], hi = hull[0];
  for (const Eigen::Vector2d& v : hull) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
  const double r2 = radius_m * radius_m;
  const std::size_t n = hull.size();
  MarkWhere(
      lo - r, hi + r,
      [&](const Eigen::Vector2d& p) {
        bool inside = n >= 3;
        for (std::size_t i = 0; i < n && inside; ++i) {
          inside = Cross(hull[(i + 1) % n] - hull[i], p - hull[i]) >= 0.0;
        }
        if (inside) return true;
        for (std::size_t i = 0; i < n; ++i) {
          if (SegmentDistance2(p, hull[i], hull[(i + 1) % n]) <= r2) return true;
        }
        return false;
      },
      g);
}

bool InBand(double z_min, double z_max, double robot_height_m) {
  return z_max > kFloorClearanceM && z_min < robot_height_m;
}

void MarkMesh(const Part& part, double radius_m, double robot_height_m, FreeSpaceGrid* g) {
  if (!part.mesh) return;
  std::vector<Eigen::Vector3d> world(part.mesh->vertices.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    world[i] = part.T_map_part * part.mesh->vertices[i].cast<double>();
  }
  for (const Eigen::Vector3i& t : part.mesh->triangles) {
    if ((t.array() < 0).any() || (t.array() >= static_cast<int>(world.size())).any()) continue;
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) box.extend(world[t[k]]);
    if (!InBand(box.min().z(), box.max().z(), robot_height_m)) continue;
    MarkRoundedBox(box.min().head<2>(), box.max().head<2>(), radius_m, g);
  }
}

}  // namespace

bool FreeSpaceGrid::cellOf(const Eigen::Vector2d& p_map_m, int* ix, int* iy) const {
  if (width <= 0 || height <= 0) return false;
  const double fx = std::floor((p_map_m.x() - origin_m.x()) / cell_size_m);
  const double fy = std::floor((p_map_m.y() - origin_m.y()) / cell_size_m);
  if (!(fx >= 0 && fy >= 0 && fx < width && fy < height)) return false;
  *ix = static_cast<int>(fx);
  *iy = static_cast<int>(fy);
  return true;
}

Eigen::Vector2d FreeSpaceGrid::cellCentre(int ix, int iy) const {
  return origin_m + cell_size_m * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

bool FreeSpaceGrid::isFree(const Eigen::Vector2d& p_map_m) const {
  int ix, iy;
  return cellOf(p_map_m, &ix, &iy) && free[static_cast<std::size_t>(iy) * width + ix] != 0;
}

FreeSpaceGrid MakeRoomFreeSpaceGrid(const std::vector<Room>& rooms,
                                    const Eigen::AlignedBox2d& bounds_m, double robot_radius_m,
                                    double cell_size_m) {
  FreeSpaceGrid g;
  g.cell_size_m = cell_size_m;
  if (!(cell_size_m > 0.0) || bounds_m.isEmpty() || !bounds_m.min().allFinite() ||
      !bounds_m.max().allFinite()) {
    return g;
  }
  // The tolerance keeps bounds that sit on a cell boundary up to rounding from adding a cell.
  constexpr double kSnap = 1e-9;
  g.origin_m = (bounds_m.min() / cell_size_m + Eigen::Vector2d::Constant(kSnap)).array().floor() *
               cell_size_m;
  const Eigen::Vector2d cells =
      ((bounds_m.max() - g.origin_m) / cell_size_m - Eigen::Vector2d::Constant(kSnap))
          .array()
          .ceil();
  if (cells.x() * cells.y() > kMaxCells) return g;
  g.width = std::max(1, static_cast<int>(cells.x()));
  g.height = std::max(1, static_cast<int>(cells.y()));
  g.free.assign(static_cast<std::size_t>(g.width) * g.height, rooms.empty() ? 1 : 0);
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(std::max(0.0, robot_radius_m));
  for (const Room& room : rooms) {
    int x0, y0, x1, y1;
    if (!CellRange(g, room.min_m - grow, room.max_m + grow, &x0, &y0, &x1, &y1)) continue;
    for (int iy = y0; iy <= y1; ++iy) {
      std::fill_n(g.free.begin() + static_cast<std::ptrdiff_t>(iy) * g.width + x0, x1 - x0 + 1, 1);
    }
  }
  return g;
}

bool BlocksRobot(ClassId class_id) {
  return class_id != ToId(SemanticClass::kFloor) && class_id != ToId(SemanticClass::kCeiling);
}

void MarkPartOccupied(const Part& part, double robot_radius_m, double robot_height_m,
                      FreeSpaceGrid* grid) {
  if (grid->free.empty()) return;
  const double r = std::max(0.0, robot_radius_m);
  if (part.shape == ShapeType::kMesh) {
    MarkMesh(part, r, robot_height_m, grid);
    return;
  }
  const Eigen::AlignedBox3d box = PartBounds(part);
  if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite() ||
      !InBand(box.min().z(), box.max().z(), robot_height_m)) {
    return;
  }
  const Eigen::Vector2d c = part.T_map_part.translation().head<2>();
  const bool upright = std::abs(part.T_map_part.linear()(2, 2)) > 1.0 - 1e-6;
  if (part.shape == ShapeType::kSphere || (part.shape == ShapeType::kCylinder && upright)) {
    MarkDisc(c, std::abs(part.size_m.x()) + r, grid);
    return;
  }
  // Boxes and tilted cylinders: the hull of the (bounding) box corners seen from above.
  const Vector3d half = part.shape == ShapeType::kBox
                            ? Vector3d(0.5 * part.size_m.cwiseAbs())
                            : Vector3d(std::abs(part.size_m.x()), std::abs(part.size_m.x()),
                                       0.5 * std::abs(part.size_m.z()));
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const Vector3d p((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                     (i & 4) ? half.z() : -half.z());
    corners.push_back((part.T_map_part * p).head<2>());
  }
  MarkPolygon(ConvexHull(corners), r, grid);
}

FreeSpaceGrid BuildFreeSpaceGrid(const Scene& scene, double robot_radius_m, double robot_height_m,
                                 double cell_size_m) {
  Eigen::AlignedBox2d bounds;
  const Eigen::AlignedBox3d box = scene.bounds();
  if (!box.isEmpty()) {
    bounds.extend(box.min().head<2>());
    bounds.extend(box.max().head<2>());
  }
  for (const Room& room : scene.rooms) {
    bounds.extend(room.min_m);
    bounds.extend(room.max_m);
  }
  FreeSpaceGrid grid = MakeRoomFreeSpaceGrid(scene.rooms, bounds, robot_radius_m, cell_size_m);
  for (const SceneObject& o : scene.objects) {
    if (!BlocksRobot(o.class_id)) continue;
    for (const Part& p : o.parts) MarkPartOccupied(p, robot_radius_m, robot_height_m, &grid);
  }
  return grid;
}

FreeComponents LabelFreeComponents(const FreeSpaceGrid& grid) {
  FreeComponents c;
  c.label.assign(grid.free.size(), -1);
  std::vector<int> queue;
  for (std::size_t seed = 0; seed < grid.free.size(); ++seed) {
    if (!grid.free[seed] || c.label[seed] >= 0) continue;
    const int id = static_cast<int>(c.size.size());
    c.size.push_back(0);
    queue.assign(1, static_cast<int>(seed));
    c.label[seed] = id;
    while (!queue.empty()) {
      const int i = queue.back();
      queue.pop_back();
      ++c.size[id];
      const int x = i % grid.width, y = i / grid.width;
      const int next[4] = {x > 0 ? i - 1 : -1, x + 1 < grid.width ? i + 1 : -1,
                           y > 0 ? i - grid.width : -1, y + 1 < grid.height ? i + grid.width : -1};
      for (int j : next) {
        if (j >= 0 && grid.free[j] && c.label[j] < 0) {
          c.label[j] = id;
          queue.push_back(j);
        }
      }
    }
  }
  return c;
}

std::vector<int> UnreachableRooms(const Scene& scene, const FreeSpaceGrid& grid) {
  std::vector<int> unreachable;
  const FreeComponents comp = LabelFreeComponents(grid);
  int sx, sy, start_label = -1;
  if (grid.cellOf(Eigen::Vector2d(scene.start_pose.x_m, scene.start_pose.y_m), &sx, &sy)) {
    start_label = comp.label[static_cast<std::size_t>(sy) * grid.width + sx];
  }
  for (int r = 0; r < static_cast<int>(scene.rooms.size()); ++r) {
    bool reached = false;
    int x0, y0, x1, y1;
    if (start_label >= 0 &&
        CellRange(grid, scene.rooms[r].min_m, scene.rooms[r].max_m, &x0, &y0, &x1, &y1)) {
      for (int iy = y0; iy <= y1 && !reached; ++iy) {
        for (int ix = x0; ix <= x1 && !reached; ++ix) {
          reached = comp.label[static_cast<std::size_t>(iy) * grid.width + ix] == start_label;
        }
      }
    }
    if (!reached) unreachable.push_back(r);
  }
  return unreachable;
}

Status PlaceStartInTheOpen(double clearance_m, double robot_radius_m, double robot_height_m,
                           Scene* scene) {
  if (!(clearance_m >= robot_radius_m) || !std::isfinite(clearance_m)) {
    return Status::Error("start clearance must be finite and >= the robot radius");
  }
  const Eigen::Vector2d start(scene->start_pose.x_m, scene->start_pose.y_m);
  const FreeSpaceGrid nav = BuildFreeSpaceGrid(*scene, robot_radius_m, robot_height_m);
  const FreeComponents components = LabelFreeComponents(nav);
  int sx = 0, sy = 0;
  if (!nav.cellOf(start, &sx, &sy) || components.label[sy * nav.width + sx] < 0) {
    return Status::Error("the start pose is not in free space");
  }
  const int component = components.label[sy * nav.width + sx];
  const FreeSpaceGrid open = BuildFreeSpaceGrid(*scene, clearance_m, robot_height_m);
  double best_d2 = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best = start;
  for (int y = 0; y < open.height; ++y) {
    for (int x = 0; x < open.width; ++x) {
      if (!open.free[y * open.width + x]) continue;
      const Eigen::Vector2d c = open.cellCentre(x, y);
      int nx = 0, ny = 0;
      if (!nav.cellOf(c, &nx, &ny) || components.label[ny * nav.width + nx] != component) continue;
      const double d2 = (c - start).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = c;  // scan order breaks ties
    }
  }
  if (!std::isfinite(best_d2)) {
    return Status::Error("no spot with " + std::to_string(clearance_m) +
                         " m of clearance around the robot's centre");
  }
  scene->start_pose.x_m = best.x();
  scene->start_pose.y_m = best.y();
  return Status::Ok();
}

}  // namespace asu::sim
