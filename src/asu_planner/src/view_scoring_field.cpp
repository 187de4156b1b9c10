#include "asu_planner/view_scoring_field.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <limits>
#include <tuple>

#include "asu_core/timing.h"
#include "asu_core/transform.h"
#include "asu_planner/panorama_rays.h"

namespace asu::planner {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Camera offsets within the info cell are rounded to this (cells) before the ray table is
// traced, so that positions whose offsets differ by rounding alone share one table.
constexpr double kOffsetQuantum = 1e-6;
constexpr std::int64_t kOffsetSteps = 1000000;  // 1 / kOffsetQuantum
constexpr double kInfoQuanta = DenseInfoGrid::kInfoQuantaPerNat;
// Extra cells around the safety map's bounds when the dense copy is re-created, so that a map
// growing by a little does not re-create it at every update.
constexpr int kDenseMarginCells = 10;

// The info cell holding the camera and the camera's offset within it in kOffsetQuantum steps
// (rounded: a position centre a hair below a cell boundary is on it).
CellIndex CameraCell(const Eigen::Vector3d& camera_m, double cell_m, std::int64_t key[3]) {
  CellIndex cell;
  for (int k = 0; k < 3; ++k) {
    const double u = camera_m[k] / cell_m;
    cell[k] = static_cast<int>(std::floor(u));
    key[k] = std::llround((u - cell[k]) * kOffsetSteps);
    if (key[k] >= kOffsetSteps) ++cell[k], key[k] = 0;
  }
  return cell;
}

// Info cells whose centre lies within [min_z_m, max_z_m]: the rays' vertical extent.
std::pair<int, int> BandCells(const VsfConfig& c, double cell_m) {
  return {static_cast<int>(std::ceil(c.min_z_m / cell_m - 0.5)),
          static_cast<int>(std::floor(c.max_z_m / cell_m - 0.5))};
}

}  // namespace

// The panorama tree for one camera offset within the camera's info cell, and what a cast reads
// of it packed per node, its cell as an offset in the dense copy (one stream through memory).
struct ViewScoringField::RayTable {
  struct Node {
    std::int32_t linear;
    std::uint32_t skip;
    std::uint16_t fine_bin;
    std::uint8_t counted;
  };
  std::int64_t key_x = 0, key_y = 0;  // camera offset in kOffsetQuantum cells
  PanoramaTree tree;
  std::vector<Node> nodes;
};

ViewScoringField::ViewScoringField(const VsfConfig& config) : config_(config) {
  assert(config_.validate().ok());
  for (int b = 0; b < config_.azimuth_bins; ++b) {
    windows_.push_back(
        FineAzimuthWindow(b * kTwoPi / config_.azimuth_bins, 0.5 * config_.horizontal_fov_rad));
  }
}

ViewScoringField::~ViewScoringField() = default;
ViewScoringField::ViewScoringField(ViewScoringField&&) noexcept = default;
ViewScoringField& ViewScoringField::operator=(ViewScoringField&&) noexcept = default;

double ViewScoringField::score(double gain, double travel_distance_m) const {
  if (!std::isfinite(travel_distance_m) || !std::isfinite(gain)) return 0.0;
  const double sigma = config_.movement_sigma_m;
  // Clamped so that kDivide stays finite for any distance (exp(700) ~ 1e304).
  const double x = std::min(700.0, travel_distance_m * travel_distance_m / (2.0 * sigma * sigma));
  switch (config_.movement) {
    case MovementForm::kMultiply:
      return gain * std::exp(-x);
    case MovementForm::kDivide:
      return gain * std::exp(x);
    case MovementForm::kNone:
      return gain;
  }
  return gain;
}

double ViewScoringField::gain(const PositionIndex& p, int bin) const {
  auto it = positions_.find(p);
  if (it == positions_.end() || bin < 0 || bin >= config_.azimuth_bins) return 0.0;
  return it->second.gain[bin];
}

double ViewScoringField::frontierVisibility(const PositionIndex& p, int bin) const {
  auto it = positions_.find(p);
  if (it == positions_.end() || bin < 0 || bin >= config_.azimuth_bins) return 0.0;
  return it->second.frontier[bin];
}

bool ViewScoringField::isSafe(const PositionIndex& p) const { return positions_.count(p) > 0; }

std::vector<PositionIndex> ViewScoringField::positions() const {
  std::vector<PositionIndex> out;
  out.reserve(positions_.size());
  for (const auto& [p, pos] : positions_) out.push_back(p);
  std::sort(out.begin(), out.end(), [](const PositionIndex& a, const PositionIndex& b) {
    return std::tie(a.y, a.x) < std::tie(b.y, b.x);
  });
  return out;
}

PositionIndex ViewScoringField::positionOf(double x_m, double y_m) const {
  return PositionIndex{static_cast<int>(std::floor(x_m / config_.cell_m)),
                       static_cast<int>(std::floor(y_m / config_.cell_m))};
}

Eigen::Vector2d ViewScoringField::centerOf(const PositionIndex& p) const {
  return Eigen::Vector2d((p.x + 0.5) * config_.cell_m, (p.y + 0.5) * config_.cell_m);
}

double ViewScoringField::azimuthOfBin(int bin) const {
  return WrapAngle(bin * kTwoPi / config_.azimuth_bins);
}

int ViewScoringField::binOfAzimuth(double azimuth_rad) const {
  const int n = config_.azimuth_bins;
  const long b = std::lround(azimuth_rad / (kTwoPi / n));
  return static_cast<int>(((b % n) + n) % n);
}

std::vector<PositionIndex> ViewScoringField::safePositions(const SafetyMap& safety) const {
  std::vector<PositionIndex> out;
  if (safety.empty()) return out;
  const GridGeometry& g = safety.geometry();
  const PositionIndex lo = positionOf(g.originXM(), g.originYM());
  const PositionIndex hi =
      positionOf(g.originXM() + g.width * g.resolution_m, g.originYM() + g.height * g.resolution_m);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const PositionIndex p{x, y};
      const Eigen::Vector2d c = centerOf(p);
      if (safety.isSafeView(c.x(), c.y())) out.push_back(p);
    }
  }
  return out;
}

void ViewScoringField::ensureTables(const InfoGrid& info) {
  if (info.cellSizeM() == info_cell_m_) return;
  info_cell_m_ = info.cellSizeM();
  tables_.clear();
  positions_.clear();
  dense_.reset();
}

int ViewScoringField::tableFor(const Eigen::Vector2d& xy_m, CellIndex* camera_cell) {
  std::int64_t key[3];
  *camera_cell =
      CameraCell(Eigen::Vector3d(xy_m.x(), xy_m.y(), config_.camera_height_m), info_cell_m_, key);
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    if (tables_[i].key_x == key[0] && tables_[i].key_y == key[1]) return static_cast<int>(i);
  }
  // The camera height, hence its z cell and offset, is the same for every position.
  const auto [kz_min, kz_max] = BandCells(config_, info_cell_m_);
  RayTable t;
  t.key_x = key[0];
  t.key_y = key[1];
  t.tree = BuildPanoramaTree(Eigen::Vector3d(key[0], key[1], key[2]) * kOffsetQuantum,
                             PanoramaDirections(config_.azimuth_step_rad, config_.vertical_fov_rad,
                                                config_.elevation_rays),
                             info_cell_m_, config_.min_range_m, config_.max_range_m,
                             kz_min - camera_cell->z(), kz_max - camera_cell->z());
  if (dense_) linearize(&t);
  tables_.push_back(std::move(t));
  return static_cast<int>(tables_.size()) - 1;
}

void ViewScoringField::linearize(RayTable* table) const {
  const PanoramaTree& tree = table->tree;
  table->nodes.resize(tree.cell.size());
  for (std::size_t i = 0; i < tree.cell.size(); ++i) {
    table->nodes[i] = {static_cast<std::int32_t>(dense_->offset(tree.cell[i])), tree.skip[i],
                       tree.fine_bin[i], tree.counted[i]};
  }
}

bool ViewScoringField::setDenseBounds(const InfoGrid& info, const SafetyMap& safety,
                                      bool keep_if_covered) {
  if (safety.empty()) return false;  // no positions: the copy in hand (if any) will do
  const double s = info_cell_m_;
  // A ray ends within max_range_m of its camera, whose cell is at most one beyond the map.
  const int reach = static_cast<int>(std::ceil(config_.max_range_m / s)) + 2;
  const GridGeometry& g = safety.geometry();
  const auto [kz_min, kz_max] = BandCells(config_, s);
  CellIndex lo(static_cast<int>(std::floor(g.originXM() / s)) - reach,
               static_cast<int>(std::floor(g.originYM() / s)) - reach, kz_min);
  CellIndex hi(static_cast<int>(std::floor((g.originXM() + g.width * g.resolution_m) / s)) + reach,
               static_cast<int>(std::floor((g.originYM() + g.height * g.resolution_m) / s)) + reach,
               kz_max);
  if (keep_if_covered && dense_ && dense_->contains(lo) && dense_->contains(hi)) return false;
  const CellIndex margin(kDenseMarginCells, kDenseMarginCells, 0);
  dense_ = std::make_unique<DenseInfoGrid>(info, lo - margin, hi + margin, config_.weights,
                                           config_.opaque_min_occupied);
  for (RayTable& t : tables_) linearize(&t);
  return true;
}

ViewScoringField::Rescore ViewScoringField::applyChanges(Position* pos) const {
  const RayTable& t = tables_[pos->table];
  const std::int64_t base = dense_->linear(pos->camera_cell);
  const std::uint32_t* mark = dense_->marks().data();
  for (std::uint32_t node : t.tree.near) {
    const std::uint32_t slot = mark[base + t.nodes[node].linear];
    if (slot && changes_[slot - 1].opacity) return Rescore::kFull;
  }
  bool any = false;
  for (std::uint32_t node : pos->seen) {
    const std::uint32_t slot = mark[base + t.nodes[node].linear];
    if (!slot) continue;
    if (changes_[slot - 1].opacity) return Rescore::kFull;
    any = true;
  }
  if (!any) return Rescore::kNone;
  for (std::uint32_t node : pos->seen) {
    const std::uint32_t slot = mark[base + t.nodes[node].linear];
    if (!slot) continue;
    pos->fine_info[t.nodes[node].fine_bin] += changes_[slot - 1].info;
    pos->fine_frontier[t.nodes[node].fine_bin] += changes_[slot - 1].frontier;
  }
  return Rescore::kDeltas;
}

void ViewScoringField::scorePosition(const PositionIndex& p, Position* out) {
  const int table = tableFor(centerOf(p), &out->camera_cell);
  out->table = table;
  const std::vector<RayTable::Node>& nodes = tables_[table].nodes;
  DenseInfoGrid& d = *dense_;
  assert(d.contains(out->camera_cell));
  const std::int64_t base = d.linear(out->camera_cell);
  const std::uint32_t now = d.nextStamp();
  out->fine_info.assign(kFineAzimuthBins, 0);
  out->fine_frontier.assign(kFineAzimuthBins, 0);
  out->seen.clear();
  std::uint32_t* state = d.stateData();
  const std::int64_t* info = d.infoData();
  const std::int32_t* frontier = d.frontierData();
  const std::uint32_t n = static_cast<std::uint32_t>(nodes.size());
  for (std::uint32_t i = 0; i < n;) {
    const RayTable::Node& node = nodes[i];
    const std::int64_t idx = base + node.linear;
    const std::uint32_t s = state[idx];
    if (node.counted && (s & DenseInfoGrid::kStampMask) != now) {
      state[idx] = (s & DenseInfoGrid::kOpaque) | now;
      out->seen.push_back(i);
      out->fine_info[node.fine_bin] += info[idx];
      out->fine_frontier[node.fine_bin] += frontier[idx];
    }
    i = (s & DenseInfoGrid::kOpaque) ? node.skip : i + 1;  // an opaque cell ends its rays
  }
  sumViews(out);
}

void ViewScoringField::sumViews(Position* pos) const {
  const int bins = config_.azimuth_bins;
  pos->gain.resize(bins);
  pos->frontier.resize(bins);
  for (int b = 0; b < bins; ++b) {
    std::int64_t info = 0, frontier = 0;
    const auto [first, count] = windows_[b];
    for (int k = 0, f = ((first % kFineAzimuthBins) + kFineAzimuthBins) % kFineAzimuthBins;
         k < count; ++k, f = f + 1 == kFineAzimuthBins ? 0 : f + 1) {
      info += pos->fine_info[f];
      frontier += pos->fine_frontier[f];
    }
    const double v = static_cast<double>(frontier);
    pos->gain[b] = static_cast<float>(config_.frontier_weight * v + info / kInfoQuanta);
    pos->frontier[b] = static_cast<float>(v);
  }
}

void ViewScoringField::update(const InfoGrid& info, const std::vector<CellIndex>& changed_cells,
                              const SafetyMap& safety, bool safety_changed, VsfUpdateStats* stats) {
  if (info.cellSizeM() != info_cell_m_ || (!dense_ && safety_changed)) {
    recomputeAll(info, safety, stats);
    return;
  }
  Stopwatch watch;
  VsfUpdateStats st;
  // 1. The changed cells' differences, in the present dense copy (cells beyond it are beyond
  // every present position's reach).
  std::vector<std::pair<CellIndex, DenseInfoGrid::Difference>> diffs;
  for (const CellIndex& c : changed_cells) {
    if (!dense_ || !dense_->contains(c)) continue;
    const DenseInfoGrid::Difference d = dense_->refresh(info, c);
    if (d.any()) diffs.emplace_back(c, d);
  }
  // 2. A larger map: a larger copy (read afresh, so it holds the new values too).
  if (safety_changed) setDenseBounds(info, safety, true);
  changes_.clear();
  std::vector<std::int64_t> marked;
  Eigen::Vector2i lo(INT_MAX, INT_MAX), hi(INT_MIN, INT_MIN);  // the changes' columns
  for (const auto& [c, d] : diffs) {
    if (!dense_->contains(c)) continue;  // a smaller map: no position left sees it
    const std::int64_t i = dense_->linear(c);
    if (dense_->marks()[i]) continue;  // listed twice: the first difference holds it all
    changes_.push_back(d);
    dense_->marks()[i] = static_cast<std::uint32_t>(changes_.size());
    marked.push_back(i);
    lo = lo.cwiseMin(c.head<2>());
    hi = hi.cwiseMax(c.head<2>());
  }
  // 3. Positions no longer safe, and new ones.
  std::vector<PositionIndex> fresh;
  if (safety_changed) {
    const std::vector<PositionIndex> safe = safePositions(safety);
    auto less = [](const PositionIndex& a, const PositionIndex& b) {
      return std::tie(a.y, a.x) < std::tie(b.y, b.x);
    };
    for (auto it = positions_.begin(); it != positions_.end();) {
      if (std::binary_search(safe.begin(), safe.end(), it->first, less)) {
        ++it;
      } else {
        it = positions_.erase(it);
        ++st.positions_removed;
      }
    }
    for (const PositionIndex& p : safe) {
      if (!positions_.count(p)) fresh.push_back(p);
    }
  }
  // 4. Positions that saw a change; a ray reaches no cell farther than the range from its
  // camera, so positions whose reach misses the changes' columns are not even scanned.
  const int reach = static_cast<int>(std::ceil(config_.max_range_m / info_cell_m_)) + 1;
  for (auto& [p, pos] : positions_) {
    if (marked.empty()) break;
    const Eigen::Vector2i cam = pos.camera_cell.head<2>();
    if ((cam.array() + reach < lo.array()).any() || (cam.array() - reach > hi.array()).any()) {
      continue;
    }
    const Rescore r = applyChanges(&pos);
    if (r == Rescore::kFull) scorePosition(p, &pos), ++st.positions_recast;
    if (r == Rescore::kDeltas) sumViews(&pos);
    if (r != Rescore::kNone) ++st.positions_rescored;
  }
  for (const PositionIndex& p : fresh) {
    Position pos;
    scorePosition(p, &pos);
    positions_.emplace(p, std::move(pos));
    ++st.positions_rescored;
    ++st.positions_recast;
  }
  for (std::int64_t i : marked) dense_->marks()[i] = 0;
  changes_.clear();
  st.positions_total = positions_.size();
  st.update_ms = watch.elapsedMs();
  if (stats) *stats = st;
}

void ViewScoringField::recomputeAll(const InfoGrid& info, const SafetyMap& safety,
                                    VsfUpdateStats* stats) {
  Stopwatch watch;
  ensureTables(info);
  VsfUpdateStats st;
  st.positions_removed = positions_.size();
  positions_.clear();
  if (safety.empty()) {
    dense_.reset();
  } else {
    setDenseBounds(info, safety, false);
    for (const PositionIndex& p : safePositions(safety)) {
      Position pos;
      scorePosition(p, &pos);
      positions_.emplace(p, std::move(pos));
    }
  }
  st.positions_total = st.positions_rescored = st.positions_recast = positions_.size();
  st.update_ms = watch.elapsedMs();
  if (stats) *stats = st;
}

double ViewScoringField::computeViewGain(const InfoGrid& info, const Eigen::Vector2d& xy_m,
                                         double azimuth_rad, double* frontier_visibility) const {
  const double s = info.cellSizeM();
  std::int64_t key[3];
  const CellIndex cam =
      CameraCell(Eigen::Vector3d(xy_m.x(), xy_m.y(), config_.camera_height_m), s, key);
  // The camera where the field puts it (offset rounding included), in cell units.
  const Eigen::Vector3d origin =
      cam.cast<double>() + Eigen::Vector3d(key[0], key[1], key[2]) * kOffsetQuantum;
  const auto [kz_min, kz_max] = BandCells(config_, s);
  const std::vector<Eigen::Vector3i> cells = TracePanorama(
      origin,
      PanoramaDirections(config_.azimuth_step_rad, config_.vertical_fov_rad,
                         config_.elevation_rays),
      s, config_.min_range_m, config_.max_range_m, kz_min, kz_max, [&](const Eigen::Vector3i& c) {
        const InfoCell* cell = info.find(c);
        return cell && cell->occupied >= config_.opaque_min_occupied;
      });
  std::vector<double> fine_info(kFineAzimuthBins, 0.0), fine_frontier(kFineAzimuthBins, 0.0);
  for (const Eigen::Vector3i& c : cells) {
    const int bin =
        FineAzimuthBinOf(std::atan2(c.y() + 0.5 - origin.y(), c.x() + 0.5 - origin.x()));
    const InfoCell* cell = info.find(c);
    fine_info[bin] += info.information(cell, config_.weights);
    fine_frontier[bin] += cell ? cell->frontier : 0;
  }
  const auto window = FineAzimuthWindow(azimuth_rad, 0.5 * config_.horizontal_fov_rad);
  const double v = FineWindowSum(fine_frontier, window);
  if (frontier_visibility) *frontier_visibility = v;
  return config_.frontier_weight * v + FineWindowSum(fine_info, window);
}

}  // namespace asu::planner
