#include "world_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asu::sim::world {

namespace {

// Objects lower than this above the floor (rugs, skirting) do not block the robot.
constexpr double kFloorClearanceM = 0.05;
// Bounds the grid's memory on very large worlds by coarsening the cells.
constexpr double kMaxCells = 4.0e6;

class Grid {
 public:
  Grid(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double cell_m, int pad)
      : cell_m_(cell_m) {
    width_ = static_cast<int>(std::ceil((max_m.x() - min_m.x()) / cell_m)) + 2 * pad;
    height_ = static_cast<int>(std::ceil((max_m.y() - min_m.y()) / cell_m)) + 2 * pad;
    width_ = std::max(width_, 1);
    height_ = std::max(height_, 1);
    origin_m_ = min_m - Eigen::Vector2d::Constant(pad * cell_m);
  }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return static_cast<std::size_t>(width_) * height_; }
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * width_ + ix; }
  Eigen::Vector2d centre(int ix, int iy) const {
    return origin_m_ + cell_m_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  int cellX(double x_m) const {
    return static_cast<int>(std::floor((x_m - origin_m_.x()) / cell_m_));
  }
  int cellY(double y_m) const {
    return static_cast<int>(std::floor((y_m - origin_m_.y()) / cell_m_));
  }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  double cellM() const { return cell_m_; }

 private:
  double cell_m_;
  int width_ = 1, height_ = 1;
  Eigen::Vector2d origin_m_;
};

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
}

// Marks the cells whose centre lies in the triangle's xy projection; with conservative set,
// also every cell its edges pass through (so vertical walls, which project to lines, count).
void MarkTriangle(const WorldTriangle& t, bool conservative, const Grid& grid,
                  std::vector<std::uint8_t>* cells) {
  const Eigen::Vector2d a = t.v[0].head<2>().cast<double>();
  const Eigen::Vector2d b = t.v[1].head<2>().cast<double>();
  const Eigen::Vector2d c = t.v[2].head<2>().cast<double>();
  const double area2 = Cross(a, b, c);
  const int x0 = std::max(0, grid.cellX(std::min({a.x(), b.x(), c.x()})));
  const int x1 = std::min(grid.width() - 1, grid.cellX(std::max({a.x(), b.x(), c.x()})));
  const int y0 = std::max(0, grid.cellY(std::min({a.y(), b.y(), c.y()})));
  const int y1 = std::min(grid.height() - 1, grid.cellY(std::max({a.y(), b.y(), c.y()})));
  if (std::abs(area2) > 1e-12) {
    const double sign = area2 > 0.0 ? 1.0 : -1.0;
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        const Eigen::Vector2d p = grid.centre(ix, iy);
        if (sign * Cross(a, b, p) >= 0.0 && sign * Cross(b, c, p) >= 0.0 &&
            sign * Cross(c, a, p) >= 0.0) {
          (*cells)[grid.index(ix, iy)] = 1;
        }
      }
    }
  }
  if (!conservative) return;
  const Eigen::Vector2d corners[3] = {a, b, c};
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d& p = corners[e];
    const Eigen::Vector2d& q = corners[(e + 1) % 3];
    const int steps = 1 + static_cast<int>(std::ceil(2.0 * (q - p).norm() / grid.cellM()));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector2d x = p + (q - p) * (static_cast<double>(s) / steps);
      const int ix = grid.cellX(x.x()), iy = grid.cellY(x.y());
      if (grid.inside(ix, iy)) (*cells)[grid.index(ix, iy)] = 1;
    }
  }
}

bool OverlapsBand(const WorldTriangle& t, double z_lo, double z_hi) {
  const float lo = std::min({t.v[0].z(), t.v[1].z(), t.v[2].z()});
  const float hi = std::max({t.v[0].z(), t.v[1].z(), t.v[2].z()});
  return hi >= z_lo && lo <= z_hi;
}

}  // namespace

Layout ComputeLayout(const Scene& scene, const LayoutConfig& config) {
  Layout layout;
  const ClassId floor_id = ToId(SemanticClass::kFloor);
  const ClassId ceiling_id = ToId(SemanticClass::kCeiling);
  const ClassId wall_id = ToId(SemanticClass::kWall);
  for (const SceneObject& o : scene.objects) {
    if (o.class_id == floor_id) layout.has_floor_objects = true;
    if (o.class_id != wall_id) continue;
    for (const Part& p : o.parts) {
      const Eigen::AlignedBox3d box = PartBounds(p);
      if (box.isEmpty()) continue;
      layout.wall_height_m =
          layout.has_walls ? std::max(layout.wall_height_m, box.max().z()) : box.max().z();
      layout.has_walls = true;
    }
  }

  const std::vector<WorldTriangle> triangles = SceneTriangles(scene);
  Eigen::AlignedBox2d floor_box;
  for (const WorldTriangle& t : triangles) {
    if (layout.has_floor_objects && t.class_id != floor_id) continue;
    for (const Eigen::Vector3f& v : t.v) floor_box.extend(v.head<2>().cast<double>());
  }
  if (floor_box.isEmpty()) return layout;

  double cell_m = config.cell_size_m;
  const Eigen::Vector2d extent_m = floor_box.sizes();
  while ((extent_m.x() / cell_m + 1.0) * (extent_m.y() / cell_m + 1.0) > kMaxCells) cell_m *= 2.0;
  const int radius_cells = static_cast<int>(std::ceil(config.robot_radius_m / cell_m));
  const Grid grid(floor_box.min(), floor_box.max(), cell_m, radius_cells + 1);
  const double cell_area_m2 = cell_m * cell_m;

  std::vector<std::uint8_t> floor(grid.size(), 0), obstacle(grid.size(), 0);
  if (layout.has_floor_objects) {
    for (const WorldTriangle& t : triangles) {
      if (t.class_id == floor_id) MarkTriangle(t, false, grid, &floor);
    }
  } else {
    const int pad = radius_cells + 1;
    for (int iy = pad; iy < grid.height() - pad; ++iy) {
      for (int ix = pad; ix < grid.width() - pad; ++ix) floor[grid.index(ix, iy)] = 1;
    }
  }
  for (const WorldTriangle& t : triangles) {
    if (t.class_id == floor_id || t.class_id == ceiling_id) continue;
    if (OverlapsBand(t, kFloorClearanceM, config.robot_height_m)) {
      MarkTriangle(t, true, grid, &obstacle);
    }
  }

  std::size_t floor_cells = 0, free_cells = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    floor_cells += floor[i];
    free_cells += floor[i] && !obstacle[i];
  }
  layout.floor_area_m2 =
      layout.has_floor_objects ? floor_cells * cell_area_m2 : extent_m.x() * extent_m.y();
  layout.free_floor_area_m2 = free_cells * cell_area_m2;

  // A cell is blocked for the robot's centre when any cell within its radius is an obstacle or
  // off the floor; the padding around the grid is off the floor, so edges are handled.
  std::vector<std::uint8_t> blocked(grid.size(), 0);
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const std::size_t i = grid.index(ix, iy);
      if (floor[i] && !obstacle[i]) continue;
      for (int dy = -radius_cells; dy <= radius_cells; ++dy) {
        for (int dx = -radius_cells; dx <= radius_cells; ++dx) {
          if (dx * dx + dy * dy > radius_cells * radius_cells) continue;
          if (grid.inside(ix + dx, iy + dy)) blocked[grid.index(ix + dx, iy + dy)] = 1;
        }
      }
    }
  }
  const Eigen::Vector2d centre_m = floor_box.center();
  layout.start_pose.x_m = centre_m.x();
  layout.start_pose.y_m = centre_m.y();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      if (blocked[grid.index(ix, iy)]) continue;
      const Eigen::Vector2d p = grid.centre(ix, iy);
      const double d2 = (p - centre_m).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        layout.start_found = true;
        layout.start_pose.x_m = p.x();
        layout.start_pose.y_m = p.y();
      }
    }
  }
  return layout;
}

}  // namespace asu::sim::world
