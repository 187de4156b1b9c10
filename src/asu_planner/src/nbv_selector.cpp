#include "asu_planner/nbv_selector.h"

#include <algorithm>
#include <cmath>

#include "asu_planner/panorama_rays.h"
#include "number_text.h"

namespace asu::planner {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Status Bad(const std::string& field, const std::string& why) {
  return Status::Error("NbvConfig." + field + " " + why);
}

ViewCandidate MakeCandidate(const ViewScoringField& field, const PositionIndex& p, int bin,
                            double score, double travel_distance_m) {
  ViewCandidate c;
  c.position = p;
  c.bin = bin;
  const Eigen::Vector2d xy = field.centerOf(p);
  c.x_m = xy.x();
  c.y_m = xy.y();
  c.azimuth_rad = field.azimuthOfBin(bin);
  c.gain = field.gain(p, bin);
  c.score = score;
  c.travel_distance_m = travel_distance_m;
  return c;
}

// nearest_frontier: a cell of the 2-D map (column, row).
struct GridCell {
  int x = 0, y = 0;
};

// Known free cells with an unknown 4-neighbour; beyond the grid counts as unknown.
std::vector<GridCell> FrontierCells(const ObstacleGrid& grid) {
  const int w = grid.geometry.width, h = grid.geometry.height;
  auto unknown = [&](int x, int y) {
    return x < 0 || y < 0 || x >= w || y >= h ||
           grid.cells[static_cast<std::size_t>(y) * w + x] == kCellUnknown;
  };
  std::vector<GridCell> out;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (grid.cells[static_cast<std::size_t>(y) * w + x] != kCellFree) continue;
      if (unknown(x - 1, y) || unknown(x + 1, y) || unknown(x, y - 1) || unknown(x, y + 1)) {
        out.push_back({x, y});
      }
    }
  }
  return out;
}

// Whether no obstacle cell lies on the grid line from a to b (Bresenham, both ends left out).
bool LineOfSight(const ObstacleGrid& grid, GridCell a, const GridCell& b) {
  const int w = grid.geometry.width, h = grid.geometry.height;
  const int dx = std::abs(b.x - a.x), dy = -std::abs(b.y - a.y);
  const int sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
  int err = dx + dy;
  for (bool first = true; a.x != b.x || a.y != b.y; first = false) {
    if (!first && a.x >= 0 && a.y >= 0 && a.x < w && a.y < h &&
        grid.cells[static_cast<std::size_t>(a.y) * w + a.x] == kCellOccupied) {
      return false;
    }
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, a.x += sx;
    if (e2 <= dx) err += dx, a.y += sy;
  }
  return true;
}

// What a camera at one view position sees of the frontier cells: within reach, in line of sight.
class FrontierSight {
 public:
  FrontierSight(const ObstacleGrid& grid, const Eigen::Vector2d& xy_m, double reach_m)
      : grid_(grid), xy_m_(xy_m), reach2_m2_(reach_m * reach_m) {
    const GridGeometry& g = grid.geometry;
    at_.x = static_cast<int>(std::floor((xy_m.x() - g.originXM()) / g.resolution_m));
    at_.y = static_cast<int>(std::floor((xy_m.y() - g.originYM()) / g.resolution_m));
  }
  // The fine azimuth bin the cell is seen in, or -1 when it is not seen.
  int fineBin(const GridCell& c) const {
    const GridGeometry& g = grid_.geometry;
    const double dx = g.originXM() + (c.x + 0.5) * g.resolution_m - xy_m_.x();
    const double dy = g.originYM() + (c.y + 0.5) * g.resolution_m - xy_m_.y();
    if (dx * dx + dy * dy > reach2_m2_ || !LineOfSight(grid_, at_, c)) return -1;
    return FineAzimuthBinOf(std::atan2(dy, dx));
  }

 private:
  const ObstacleGrid& grid_;
  Eigen::Vector2d xy_m_;
  double reach2_m2_;
  GridCell at_;
};

bool InWindow(int fine_bin, const std::pair<int, int>& window) {
  return ((fine_bin - window.first) % kFineAzimuthBins + kFineAzimuthBins) % kFineAzimuthBins <
         window.second;
}

}  // namespace

Status NbvConfig::validate() const {
  if (!std::isfinite(min_view_score)) return Bad("min_view_score", "must be finite");
  if (min_frontier_cells < 1) return Bad("min_frontier_cells", "must be >= 1");
  if (!(frontier_reach_m > 0.0) || !std::isfinite(frontier_reach_m)) {
    return Bad("frontier_reach_m", "must be > 0 m");
  }
  if (!std::isfinite(blacklist_radius_m) || blacklist_radius_m < 0.0) {
    return Bad("blacklist_radius_m", "must be >= 0 m");
  }
  if (!std::isfinite(min_goal_distance_m) || min_goal_distance_m < 0.0) {
    return Bad("min_goal_distance_m", "must be >= 0 m");
  }
  return Status::Ok();
}

NbvSelector::NbvSelector(const NbvConfig& config) : config_(config) {}

void NbvSelector::blacklist(const Eigen::Vector2d& xy_m) { blacklist_.push_back(xy_m); }

bool NbvSelector::isBlacklisted(const Eigen::Vector2d& xy_m) const {
  for (const Eigen::Vector2d& b : blacklist_) {
    if ((xy_m - b).norm() <= config_.blacklist_radius_m) return true;
  }
  return false;
}

void NbvSelector::excludeView(const PositionIndex& position, int bin) {
  if (!isExcluded(position, bin)) excluded_.emplace_back(position, bin);
}

bool NbvSelector::isExcluded(const PositionIndex& position, int bin) const {
  for (const auto& [p, b] : excluded_) {
    if (p == position && b == bin) return true;
  }
  return false;
}

NbvResult NbvSelector::select(const ViewScoringField& field, const TravelDistanceMap& travel,
                              const Eigen::Vector2d& robot_xy_m, const SafetyMap* safety,
                              std::vector<ViewCandidate>* per_position) const {
  NbvResult result;
  if (per_position) per_position->clear();
  const std::vector<PositionIndex> positions = field.positions();  // sorted (y, x)
  if (positions.empty()) {
    result.reason = "no safe view";
    return result;
  }
  const int bins = field.config().azimuth_bins;
  const bool field_strategy = config_.strategy == NbvStrategy::kField;
  std::size_t too_close = 0;
  // Candidates are visited in (y, x, bin) order and only a strictly better one replaces the
  // best, so ties go to the first in that order: deterministic, whatever the field's storage.
  std::optional<ViewCandidate> best;
  std::vector<ViewCandidate> frontier_candidates;  // nearest_frontier: the positions considered
  for (const PositionIndex& p : positions) {
    const Eigen::Vector2d xy = field.centerOf(p);
    if (isBlacklisted(xy)) {
      result.views_blacklisted += bins;
      continue;
    }
    const double d = travel.distanceM(xy.x(), xy.y());
    if (!std::isfinite(d)) {
      result.views_unreachable += bins;
      continue;
    }
    if (config_.min_goal_distance_m > 0.0 &&
        (xy - robot_xy_m).norm() < config_.min_goal_distance_m) {
      too_close += bins;
      continue;
    }
    result.views_considered += bins;
    int position_best = -1;
    double position_gain = 0.0;
    for (int b = 0; b < bins; ++b) {
      if (!excluded_.empty() && isExcluded(p, b)) continue;
      const double g = field.gain(p, b);
      result.max_gain = std::max(result.max_gain, g);
      if (!field_strategy) continue;
      if (position_best < 0 || g > position_gain) position_best = b, position_gain = g;
      const double s = field.score(g, d);
      if (!best || s > best->score || (s == best->score && d < best->travel_distance_m)) {
        best = MakeCandidate(field, p, b, s, d);
      }
    }
    if (field_strategy) {
      if (per_position && position_best >= 0) {
        per_position->push_back(
            MakeCandidate(field, p, position_best, field.score(position_gain, d), d));
      }
      continue;
    }
    ViewCandidate c;
    c.position = p;
    c.travel_distance_m = d;
    frontier_candidates.push_back(c);
  }

  if (result.views_considered == 0) {
    if (result.views_blacklisted == 0 && too_close == 0) {
      result.reason = "no reachable view";
    } else {
      result.reason = "no reachable view left: " + std::to_string(result.views_unreachable) +
                      " unreachable, " + std::to_string(result.views_blacklisted) +
                      " blacklisted, " + std::to_string(too_close) +
                      " nearer than min_goal_distance_m";
    }
    return result;
  }
  if (!field_strategy) {
    return selectNearestFrontier(field, safety, std::move(frontier_candidates), result);
  }
  if (!best) {
    result.reason = "every reachable view has been taken already";
    return result;
  }
  if (best->score < config_.min_view_score) {
    result.reason = "no view with score >= min_view_score " + ShortText(config_.min_view_score) +
                    " (best " + ShortText(best->score) + ")";
    best.reset();
  }
  result.best = best;
  return result;
}

NbvResult NbvSelector::selectNearestFrontier(const ViewScoringField& field, const SafetyMap* safety,
                                             std::vector<ViewCandidate> candidates,
                                             NbvResult result) const {
  if (!safety || safety->empty()) {
    result.reason = "nearest_frontier needs the 2-D map";
    return result;
  }
  const ObstacleGrid& grid = safety->grid();
  const int bins = field.config().azimuth_bins;
  std::vector<std::pair<int, int>> windows;  // per azimuth bin, as the field sums its views
  for (int b = 0; b < bins; ++b) {
    windows.push_back(
        FineAzimuthWindow(b * kTwoPi / bins, 0.5 * field.config().horizontal_fov_rad));
  }
  // The frontier cells no reached view saw.
  std::vector<FrontierSight> reached;
  for (const auto& [p, b] : excluded_) {
    reached.emplace_back(grid, field.centerOf(p), config_.frontier_reach_m);
  }
  const std::vector<GridCell> frontier = FrontierCells(grid);
  std::vector<GridCell> open;
  for (const GridCell& f : frontier) {
    bool seen = false;
    for (std::size_t i = 0; i < reached.size() && !seen; ++i) {
      const int fine = reached[i].fineBin(f);
      seen = fine >= 0 && InWindow(fine, windows[excluded_[i].second]);
    }
    if (!seen) open.push_back(f);
  }
  // The nearest position that sees enough of them (ties: the first in (y, x) order).
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const ViewCandidate& a, const ViewCandidate& b) {
                     return a.travel_distance_m < b.travel_distance_m;
                   });
  std::vector<int> fine_count(kFineAzimuthBins);
  for (const ViewCandidate& c : candidates) {
    const FrontierSight sight(grid, field.centerOf(c.position), config_.frontier_reach_m);
    std::fill(fine_count.begin(), fine_count.end(), 0);
    bool any = false;
    for (const GridCell& f : open) {
      const int fine = sight.fineBin(f);
      if (fine >= 0) ++fine_count[fine], any = true;
    }
    if (!any) continue;
    int best_bin = -1, most = 0;
    for (int b = 0; b < bins; ++b) {
      if (!excluded_.empty() && isExcluded(c.position, b)) continue;
      int n = 0;
      const auto [first, count] = windows[b];
      for (int k = 0; k < count; ++k) {
        n += fine_count[((first + k) % kFineAzimuthBins + kFineAzimuthBins) % kFineAzimuthBins];
      }
      if (n > most) best_bin = b, most = n;
    }
    if (most >= config_.min_frontier_cells) {
      const double d = c.travel_distance_m;
      result.best = MakeCandidate(field, c.position, best_bin,
                                  field.score(field.gain(c.position, best_bin), d), d);
      return result;
    }
  }
  result.reason = "no reachable view sees min_frontier_cells " +
                  std::to_string(config_.min_frontier_cells) + " frontier cells within " +
                  ShortText(config_.frontier_reach_m) + " m (" + std::to_string(frontier.size()) +
                  " on the 2-D map, " + std::to_string(frontier.size() - open.size()) +
                  " of them seen from reached views)";
  return result;
}

}  // namespace asu::planner
