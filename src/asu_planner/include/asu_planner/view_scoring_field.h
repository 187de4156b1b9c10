// The view scoring field (paper Section 3.4): views v = (x, y, theta) on a grid of cell_m cells
// (0.4 m) x azimuth_bins camera azimuths (36), the camera at camera_height_m above the cell
// centre, looking horizontally along theta (map frame), with the camera's field of view and
// depth range. For each safe view (SafetyMap::isSafeView at the cell centre) the field stores
//   gain(v) = frontier_weight * V(v) + sum over the info cells the frustum really sees of I(c)
// where V counts frontier voxels in the seen cells and I is InfoGrid::information (alpha, beta).
// "Really sees": rays from the camera through the InfoGrid (Amanatides-Woo traversal of the
// coarse cells) stop at the first opaque cell (occupied voxels >= opaque_min_occupied), which is
// itself counted; cells outside [min_z_m, max_z_m] end a ray. Each seen cell counts once per view.
//
// The movement term is applied on top of the stored gains when the field is read (score()),
// because it depends on where the robot is:
//   kMultiply (default): F = gain * L,   L = exp(-d^2 / (2 sigma^2)), d = travel distance
//   kDivide (the paper's printed eq. 7): F = gain / L   (rewards far views: kept for comparison)
//   kNone: F = gain
//
// Panorama: per position, rays every azimuth_step_rad x elevation_rays rows within the vertical
// field of view; a seen cell is binned by the azimuth of its centre (fine bins of 1 degree) and
// a view sums the fine bins whose centre lies within the horizontal field of view of its
// azimuth: all 36 orientations for the price of one cast. A ray starts at the camera and runs to
// max_range_m; cells it crosses within min_range_m are not counted (the depth camera does not
// see them) but an opaque one still blocks. A cell a ray only touches (a corner or an edge) is
// skipped.
//
// Incremental: each position keeps the list of info cells its rays reached; update() re-scores
// only positions that saw a changed info cell (a cell turning opaque or transparent was itself
// seen, or lies within min_range_m), positions whose safety changed, and new positions. When no
// cell a position saw changed opacity, the value differences are added to its per-bin sums
// (fixed point: the result equals a recompute exactly); otherwise its panorama is cast again.
//
// Speed: the camera sits at the same place within its info cell for every position whose centre
// has the same offset to the info grid (all of them when cell_m is a multiple of the info cell),
// so the panorama's rays are traced once into a prefix tree of relative cells
// (panorama_rays.h), and a position walks the tree over a dense copy of the info grid (values,
// opacity) kept up to date from the changed cells.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "asu_core/status.h"
#include "asu_planner/dense_info_grid.h"
#include "asu_planner/info_grid.h"
#include "asu_planner/safety_map.h"

namespace asu::planner {

enum class MovementForm { kMultiply, kDivide, kNone };
const char* MovementFormName(MovementForm form);
bool MovementFormFromName(const std::string& name, MovementForm* form);

struct VsfConfig {
  double cell_m = 0.4;
  int azimuth_bins = 36;
  double camera_height_m = 1.0;
  double horizontal_fov_rad = 1.0708;  // Kinect v1 (2 atan(320 / 525))
  double vertical_fov_rad = 0.8483;    // 2 atan(240 / 525)
  double min_range_m = 0.5;
  double max_range_m = 4.5;
  double min_z_m = 0.0;  // rays end outside [min_z_m, max_z_m]
  double max_z_m = 2.8;
  int opaque_min_occupied = 8;       // occupied voxels that make an info cell block the view
  double azimuth_step_rad = 0.0349;  // 2 degrees between panorama rays
  int elevation_rays = 12;
  double frontier_weight = 1.0;  // weight of V (the paper uses alpha)
  MovementForm movement = MovementForm::kMultiply;
  double movement_sigma_m = 8.0;  // sigma of L (docs/benchmarks.md, Exploration: 4 m chased scraps)
  // alpha, beta and the unknown-voxel gain of I(c) (the objective's weights: the field reads
  // the information grid with these).
  InfoWeights weights;
  Status validate() const;
};

// Index of a view position: x = floor(x_m / cell_m), y likewise.
struct PositionIndex {
  int x = 0, y = 0;
  bool operator==(const PositionIndex& o) const { return x == o.x && y == o.y; }
};
struct PositionIndexHash {
  std::size_t operator()(const PositionIndex& p) const {
    return static_cast<std::size_t>(p.x) * 73856093u ^ static_cast<std::size_t>(p.y) * 19349669u;
  }
};

struct VsfUpdateStats {
  std::size_t positions_total = 0;     // safe positions in the field after the update
  std::size_t positions_rescored = 0;  // positions whose views were recomputed
  std::size_t positions_recast = 0;    // of those, panoramas cast again (the rest: differences)
  std::size_t positions_removed = 0;   // no longer safe
  double update_ms = 0.0;
};

class ViewScoringField {
 public:
  explicit ViewScoringField(const VsfConfig& config);  // config must validate() (asserted)
  ~ViewScoringField();
  ViewScoringField(ViewScoringField&&) noexcept;
  ViewScoringField& operator=(ViewScoringField&&) noexcept;

  // Brings the field up to date with the info grid (its changed cells since the last update are
  // passed in, usually InfoGrid::takeChanged()) and the safety map. safety_changed: the 2-D map
  // is new (positions' safety is re-evaluated over the map's bounds).
  void update(const InfoGrid& info, const std::vector<CellIndex>& changed_cells,
              const SafetyMap& safety, bool safety_changed, VsfUpdateStats* stats = nullptr);
  // Everything recomputed from scratch (a reference for the incremental update).
  void recomputeAll(const InfoGrid& info, const SafetyMap& safety, VsfUpdateStats* stats = nullptr);

  // Stored gain of one view (0 for unsafe or unknown positions) and frontier count V alone.
  double gain(const PositionIndex& p, int bin) const;
  double frontierVisibility(const PositionIndex& p, int bin) const;
  // F with the movement term; travel_distance_m is the distance the robot must drive to reach
  // the position (NaN or inf: unreachable, F = 0).
  double score(double gain, double travel_distance_m) const;

  bool isSafe(const PositionIndex& p) const;
  std::vector<PositionIndex> positions() const;  // safe positions, sorted (y, x)
  PositionIndex positionOf(double x_m, double y_m) const;
  Eigen::Vector2d centerOf(const PositionIndex& p) const;
  double azimuthOfBin(int bin) const;  // bin * 2 pi / azimuth_bins, wrapped to (-pi, pi]
  int binOfAzimuth(double azimuth_rad) const;
  const VsfConfig& config() const { return config_; }

  // The gain of one view computed directly from the info grid (a plain per-ray traversal with
  // hash look-ups, no table, no dense copy, no stored state): the reference the tests compare
  // the field against. Also the view's frontier count V when frontier_visibility is given.
  double computeViewGain(const InfoGrid& info, const Eigen::Vector2d& xy_m, double azimuth_rad,
                         double* frontier_visibility = nullptr) const;

 private:
  struct RayTable;  // view_scoring_field.cpp: a PanoramaTree for one camera offset
  struct Position {
    std::vector<float> gain;      // azimuth_bins
    std::vector<float> frontier;  // azimuth_bins
    // Per fine azimuth bin, over the seen cells: information in fixed point (2^-24 nats) and
    // frontier voxels. Integers, so that adding a changed cell's difference gives exactly the
    // sums a recompute makes, whatever the order.
    std::vector<std::int64_t> fine_info;
    std::vector<std::int32_t> fine_frontier;
    std::vector<std::uint32_t> seen;  // tree nodes of the position's table that counted a cell
    CellIndex camera_cell;            // info cell holding the camera
    int table = 0;                    // index into tables_
  };
  enum class Rescore { kNone, kDeltas, kFull };

  void ensureTables(const InfoGrid& info);
  int tableFor(const Eigen::Vector2d& xy_m, CellIndex* camera_cell);
  void linearize(RayTable* table) const;
  // Re-creates the dense copy over the safety map's bounds plus the rays' reach; false when
  // keep_if_covered and the present copy already covers them (then nothing is done).
  bool setDenseBounds(const InfoGrid& info, const SafetyMap& safety, bool keep_if_covered);
  std::vector<PositionIndex> safePositions(const SafetyMap& safety) const;  // sorted (y, x)
  // What the flagged changes mean for a position: nothing, value differences of seen cells
  // (applied to its fine bins here), or a seen or near cell changed opacity (full re-cast).
  Rescore applyChanges(Position* pos) const;
  void scorePosition(const PositionIndex& p, Position* out);
  void sumViews(Position* pos) const;

  VsfConfig config_;
  std::unordered_map<PositionIndex, Position, PositionIndexHash> positions_;
  double info_cell_m_ = 0.0;  // the info grid the tables were traced for (0: none yet)
  std::vector<RayTable> tables_;
  std::unique_ptr<DenseInfoGrid> dense_;
  std::vector<DenseInfoGrid::Difference> changes_;  // of the update in progress; dense_ marks
  std::vector<std::pair<int, int>> windows_;        // per azimuth bin: its fine bins {first, count}
};

}  // namespace asu::planner
