#include "asu_planner/panorama_rays.h"

#include <algorithm>
#include <set>
#include <tuple>
#include <unordered_map>

namespace asu::planner {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kFineBinRad = kTwoPi / kFineAzimuthBins;
// Slack on the window's edges: a fine bin centre exactly on the edge is inside whatever the
// rounding of the view azimuth.
constexpr double kWindowToleranceRad = 1e-9;

}  // namespace

int FineAzimuthBinOf(double azimuth_rad) {
  double a = std::fmod(azimuth_rad, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return std::min(kFineAzimuthBins - 1, static_cast<int>(a / kFineBinRad));
}

std::pair<int, int> FineAzimuthWindow(double azimuth_rad, double half_fov_rad) {
  if (half_fov_rad >= 0.5 * kTwoPi) return {0, kFineAzimuthBins};
  const double lo = (azimuth_rad - half_fov_rad - kWindowToleranceRad) / kFineBinRad - 0.5;
  const double hi = (azimuth_rad + half_fov_rad + kWindowToleranceRad) / kFineBinRad - 0.5;
  const int first = static_cast<int>(std::ceil(lo));
  const int last = static_cast<int>(std::floor(hi));
  return {first, std::clamp(last - first + 1, 0, kFineAzimuthBins)};
}

double FineWindowSum(const std::vector<double>& fine, std::pair<int, int> window) {
  double sum = 0.0;
  int i = ((window.first % kFineAzimuthBins) + kFineAzimuthBins) % kFineAzimuthBins;
  for (int n = 0; n < window.second; ++n) {
    sum += fine[i];
    if (++i == kFineAzimuthBins) i = 0;
  }
  return sum;
}

std::vector<Eigen::Vector3d> PanoramaDirections(double azimuth_step_rad, double vertical_fov_rad,
                                                int elevation_rays) {
  const int azimuths = std::max(1, static_cast<int>(std::lround(kTwoPi / azimuth_step_rad)));
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<std::size_t>(azimuths) * std::max(0, elevation_rays));
  for (int a = 0; a < azimuths; ++a) {
    const double az = a * kTwoPi / azimuths;
    for (int e = 0; e < elevation_rays; ++e) {
      const double el = (-0.5 + (e + 0.5) / elevation_rays) * vertical_fov_rad;
      dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
  return dirs;
}

PanoramaTree BuildPanoramaTree(const Eigen::Vector3d& offset_cells,
                               const std::vector<Eigen::Vector3d>& dirs, double cell_m,
                               double min_range_m, double max_range_m, int min_z_cell,
                               int max_z_cell) {
  // The tree in insertion order first: node -> children (in order of first use, so the layout
  // is a function of the rays alone).
  struct Node {
    Eigen::Vector3i cell;
    bool counted;
    std::vector<std::uint32_t> children;
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> roots;
  // Key: parent (or ~0 for a root) and the cell, packed; cells are within +-1024 of the camera.
  std::unordered_map<std::uint64_t, std::uint32_t> child_of;
  auto key = [](std::uint32_t parent, const Eigen::Vector3i& c) {
    const std::uint64_t packed = (static_cast<std::uint64_t>(c.x() + 1024) << 22) |
                                 (static_cast<std::uint64_t>(c.y() + 1024) << 11) |
                                 static_cast<std::uint64_t>(c.z() + 1024);
    return (static_cast<std::uint64_t>(parent) + 1) << 33 | packed;
  };
  std::size_t ray_steps = 0;
  for (const Eigen::Vector3d& dir : dirs) {
    std::uint32_t parent = ~0u;
    TraceCells(offset_cells, dir, cell_m, max_range_m,
               [&](const Eigen::Vector3i& c, double, double t_exit) {
                 if (c.z() < min_z_cell || c.z() > max_z_cell) return false;
                 ++ray_steps;
                 const bool counted = t_exit > min_range_m;
                 auto [it, inserted] = child_of.emplace(key(parent, c), 0u);
                 if (inserted) {
                   it->second = static_cast<std::uint32_t>(nodes.size());
                   nodes.push_back(Node{c, counted, {}});
                   (parent == ~0u ? roots : nodes[parent].children).push_back(it->second);
                 }
                 // Rays sharing a prefix reach its cells under the same conditions, so a cell
                 // counted by one of them is seen: the node counts when any of its rays does.
                 if (counted) nodes[it->second].counted = true;
                 parent = it->second;
                 return true;
               });
  }
  // Depth-first pre-order with subtree ends.
  PanoramaTree tree;
  tree.ray_steps = ray_steps;
  const std::size_t n = nodes.size();
  tree.cell.reserve(n);
  tree.counted.reserve(n);
  tree.fine_bin.reserve(n);
  tree.skip.assign(n, 0);
  std::set<std::tuple<int, int, int>> near_cells;
  struct Frame {
    std::uint32_t node, out;  // out: the node's position in pre-order
    std::size_t next_child;
  };
  std::vector<Frame> stack;
  for (std::uint32_t root : roots) {
    stack.push_back({root, 0, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next_child == 0) {
        const Node& node = nodes[f.node];
        f.out = static_cast<std::uint32_t>(tree.cell.size());
        tree.cell.push_back(node.cell);
        tree.counted.push_back(node.counted);
        tree.fine_bin.push_back(static_cast<std::uint16_t>(FineAzimuthBinOf(std::atan2(
            node.cell.y() + 0.5 - offset_cells.y(), node.cell.x() + 0.5 - offset_cells.x()))));
        const auto c = std::make_tuple(node.cell.x(), node.cell.y(), node.cell.z());
        if (!node.counted && near_cells.insert(c).second) {
          tree.near.push_back(f.out);
        }
      }
      if (f.next_child < nodes[f.node].children.size()) {
        const std::uint32_t child = nodes[f.node].children[f.next_child++];
        stack.push_back({child, 0, 0});
      } else {
        tree.skip[f.out] = static_cast<std::uint32_t>(tree.cell.size());
        stack.pop_back();
      }
    }
  }
  return tree;
}

}  // namespace asu::planner
