#include "asu_planner/view_scoring_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "asu_core/timing.h"

namespace asu::planner {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr float kUnknownCell = 0.3f * 64 * 0.0512f;  // beta * 64 voxels * unknown gain

// A 2-D map of 5 cm cells over [x0, x1) x [y0, y1), free except where occupied(x, y).
SafetyMap MakeSafety(double x0, double y0, double x1, double y1,
                     const std::function<bool(double, double)>& occupied) {
  ObstacleGrid g;
  g.geometry.resolution_m = 0.05;
  g.geometry.min_ix = static_cast<int>(std::floor(x0 / 0.05));
  g.geometry.min_iy = static_cast<int>(std::floor(y0 / 0.05));
  g.geometry.width = static_cast<int>(std::lround((x1 - x0) / 0.05));
  g.geometry.height = static_cast<int>(std::lround((y1 - y0) / 0.05));
  for (int iy = 0; iy < g.geometry.height; ++iy) {
    for (int ix = 0; ix < g.geometry.width; ++ix) {
      const double x = (g.geometry.min_ix + ix + 0.5) * 0.05,
                   y = (g.geometry.min_iy + iy + 0.5) * 0.05;
      g.cells.push_back(occupied(x, y) ? kCellOccupied : kCellFree);
    }
  }
  return SafetyMap(g, SafetyConfig());
}

SafetyMap OpenFloor(double x0, double y0, double x1, double y1) {
  return MakeSafety(x0, y0, x1, y1, [](double, double) { return false; });
}

void Opaque(InfoGrid* grid, const CellIndex& c, float semantic = 0.f) {
  grid->setGeometry(c, 64, 64, 0, 0.f);
  grid->setSemantic(c, semantic);
}

// One ray per quadrant along the axes, at camera height: every cell is computed by hand. The
// camera of position (0, 0) sits at (0.2, 0.2, 1.0), a corner of info cells, so the +x ray runs
// through cells (k, 1, 5); it counts cells leaving it beyond 0.5 m (k >= 3) up to 4.5 m (k <= 23).
TEST(ViewScoringField, HandComputedAxisRays) {
  VsfConfig c;
  c.azimuth_bins = 4;
  c.azimuth_step_rad = kPi / 2;
  c.elevation_rays = 1;
  c.vertical_fov_rad = 0.1;
  c.horizontal_fov_rad = 0.5;  // +-14.3 deg: the +x cells' centres lie within 11.4 deg
  ViewScoringField field(c);
  InfoGrid info;
  const SafetyMap safety = OpenFloor(-1.0, -1.0, 1.4, 1.4);
  const PositionIndex p{0, 0};

  field.recomputeAll(info, safety);
  ASSERT_TRUE(field.isSafe(p));
  EXPECT_NEAR(field.gain(p, 0), 21 * kUnknownCell, 1e-4);  // 20.40192
  EXPECT_NEAR(field.gain(p, 2), 21 * kUnknownCell, 1e-4);  // the -x ray alike
  EXPECT_EQ(field.frontierVisibility(p, 0), 0.0);

  // A frontier cell on the ray: its 54 unknown voxels + 4 frontier voxels (frontier_weight 1).
  info.setGeometry(CellIndex(5, 1, 5), 10, 0, 4, 0.f);
  field.recomputeAll(info, safety);
  EXPECT_NEAR(field.gain(p, 0), 20 * kUnknownCell + 0.3 * 54 * 0.0512 + 4.0, 1e-4);
  EXPECT_EQ(field.frontierVisibility(p, 0), 4.0);

  // An opaque cell at k = 10 ends the ray there (counted, 0 information: fully known).
  Opaque(&info, CellIndex(10, 1, 5));
  field.recomputeAll(info, safety);
  EXPECT_NEAR(field.gain(p, 0), 6 * kUnknownCell + 0.3 * 54 * 0.0512 + 4.0, 1e-4);
  // Within min_range an opaque cell is not counted but still blocks the ray.
  Opaque(&info, CellIndex(2, 1, 5), 50.f);
  field.recomputeAll(info, safety);
  EXPECT_EQ(field.gain(p, 0), 0.0);
  EXPECT_NEAR(field.gain(p, 2), 21 * kUnknownCell, 1e-4);  // the other side is untouched
  EXPECT_NEAR(field.computeViewGain(info, field.centerOf(p), 0.0), 0.0, 1e-9);
  EXPECT_NEAR(field.computeViewGain(info, field.centerOf(p), kPi), 21 * kUnknownCell, 1e-4);
}

// Semantics only (beta 0: unknown and known-empty space are worth nothing). A wall of opaque
// cells worth 1 each at x in [2.0, 2.2), cells worth 1000 behind it.
struct WallScene {
  InfoGrid info;
  void wall(bool opaque) {
    for (int y = -15; y <= 15; ++y) {
      for (int z = 0; z <= 13; ++z) {
        info.setGeometry(CellIndex(10, y, z), 64, opaque ? 64 : 0, 0, 0.f);
        info.setSemantic(CellIndex(10, y, z), 1.f);
      }
    }
  }
  void treasure() {
    for (int x = 11; x <= 14; ++x) {
      for (int y = -15; y <= 15; ++y) {
        for (int z = 0; z <= 13; ++z) info.setSemantic(CellIndex(x, y, z), 1000.f);
      }
    }
  }
};

TEST(ViewScoringField, AViewBehindAWallGainsOnlyTheWall) {
  VsfConfig c;
  c.weights.beta = 0.0;
  const SafetyMap safety = OpenFloor(-1.0, -1.0, 1.4, 1.4);
  const PositionIndex p{0, 0};  // camera at (0.2, 0.2), 1.8 m before the wall
  WallScene bare, hidden, open;
  bare.wall(true);
  hidden.wall(true);
  hidden.treasure();
  open.wall(false);
  open.treasure();
  ViewScoringField f_bare(c), f_hidden(c), f_open(c);
  f_bare.recomputeAll(bare.info, safety);
  f_hidden.recomputeAll(hidden.info, safety);
  f_open.recomputeAll(open.info, safety);

  const double wall_gain = f_bare.gain(p, 0);  // facing +x: the wall cells seen, 1 each
  EXPECT_GT(wall_gain, 50.0);
  EXPECT_EQ(wall_gain, std::round(wall_gain));
  EXPECT_EQ(f_hidden.gain(p, 0), wall_gain);  // the treasure behind the wall adds nothing
  EXPECT_GT(f_open.gain(p, 0), 1000.0);       // without the wall it is seen
  // Facing away (bin 18 = pi) sees nothing of wall or treasure.
  EXPECT_EQ(f_hidden.gain(p, 18), 0.0);
  EXPECT_EQ(f_open.gain(p, 18), 0.0);
  // The reference traversal agrees.
  EXPECT_NEAR(f_hidden.computeViewGain(hidden.info, f_hidden.centerOf(p), 0.0), wall_gain, 1e-6);
  EXPECT_NEAR(f_open.computeViewGain(open.info, f_open.centerOf(p), 0.0), f_open.gain(p, 0), 1e-3);
}

TEST(ViewScoringField, ViewsKeepTheirClearanceFromObstacles) {
  // A 4 x 4 m room with 10 cm walls and a 0.4 m pillar in the middle.
  auto occupied = [](double x, double y) {
    const bool wall = x < 0.1 || y < 0.1 || x > 3.9 || y > 3.9;
    const bool pillar = x > 1.8 && x < 2.2 && y > 1.8 && y < 2.2;
    return wall || pillar;
  };
  const SafetyMap safety = MakeSafety(0.0, 0.0, 4.0, 4.0, occupied);
  ViewScoringField field{VsfConfig()};
  InfoGrid info;
  field.recomputeAll(info, safety);
  ASSERT_FALSE(field.positions().empty());
  std::size_t unsafe = 0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) {
      const PositionIndex p{x, y};
      const Eigen::Vector2d ctr = field.centerOf(p);
      const double d = safety.obstacleDistanceM(ctr.x(), ctr.y());
      if (field.isSafe(p)) {
        EXPECT_GE(d, 0.35 - 1e-6) << "position " << x << ", " << y;
        EXPECT_GT(field.gain(p, 0), 0.0);
      } else {
        ++unsafe;
        EXPECT_EQ(field.gain(p, 0), 0.0);
      }
    }
  }
  EXPECT_GT(unsafe, 36u);  // the ring along the walls and the pillar's neighbours
  EXPECT_FALSE(field.isSafe(field.positionOf(2.2, 2.2)));  // next to the pillar
  EXPECT_FALSE(field.isSafe(field.positionOf(0.2, 2.0)));  // 0.1 m from the wall
}

// A random room: walls, furniture, semantics, frontiers; random changes near a random robot.
struct RandomScene {
  std::mt19937 rng{12345};
  InfoGrid info;
  int box_x = 0;  // cell of a movable obstacle in the 2-D map

  void randomCell(const CellIndex& c) {
    const int kind = rng() % 5;
    if (kind == 0) {
      Opaque(&info, c, (rng() % 100) * 0.05f);
    } else if (kind == 1) {
      info.setGeometry(c, 0, 0, 0, 0.f);  // unknown again
      info.setSemantic(c, 0.f);
    } else {
      const std::uint16_t known = 20 + rng() % 45;
      info.setGeometry(c, known, rng() % 8, rng() % 6, (rng() % 100) * 0.01f);
      info.setSemantic(c, kind == 2 ? (rng() % 100) * 0.1f : 0.f);
    }
  }
  // New values, the same opacity (the field adds differences instead of casting again).
  void randomValues(const CellIndex& c) {
    const InfoCell* old = info.find(c);
    const std::uint16_t occupied = old ? old->occupied : 0;
    const std::uint16_t known = std::max<int>(occupied, 1 + rng() % 64);
    info.setGeometry(c, known, occupied, rng() % 6, (rng() % 100) * 0.01f);
    info.setSemantic(c, (rng() % 100) * 0.1f);
  }
  SafetyMap safety() const {
    const double bx = 1.0 + 0.4 * box_x;
    return MakeSafety(-0.5, -0.5, 6.5, 5.5, [bx](double x, double y) {
      return x < -0.3 || y < -0.3 || x > 6.3 || y > 5.3 ||
             (x > bx && x < bx + 0.3 && y > 2 && y < 2.3);
    });
  }
};

void ExpectSameField(const ViewScoringField& a, const ViewScoringField& b) {
  const std::vector<PositionIndex> pa = a.positions(), pb = b.positions();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_TRUE(pa[i] == pb[i]);
    for (int bin = 0; bin < a.config().azimuth_bins; ++bin) {
      // Exactly: float for float.
      ASSERT_EQ(a.gain(pa[i], bin), b.gain(pa[i], bin)) << pa[i].x << "," << pa[i].y << " " << bin;
      ASSERT_EQ(a.frontierVisibility(pa[i], bin), b.frontierVisibility(pa[i], bin));
    }
  }
}

TEST(ViewScoringField, IncrementalUpdateEqualsRecomputeAll) {
  RandomScene scene;
  for (int x = -2; x <= 32; ++x) {
    for (int y = -2; y <= 27; ++y) {
      for (int z = 0; z <= 13; ++z) {
        if (scene.rng() % 3 == 0) scene.randomCell(CellIndex(x, y, z));
      }
    }
  }
  scene.info.takeChanged();
  SafetyMap safety = scene.safety();
  ViewScoringField incremental{VsfConfig()};
  incremental.recomputeAll(scene.info, safety);
  std::size_t rescored = 0, recast = 0;
  for (int round = 0; round < 12; ++round) {
    // Changes within 4.5 m of a random robot position: new cells, opacity both ways, erasures.
    const double rx = (scene.rng() % 30) * 0.2, ry = (scene.rng() % 25) * 0.2;
    for (int i = 0; i < 150; ++i) {
      const double a = (scene.rng() % 3600) * kPi / 1800, r = (scene.rng() % 450) * 0.01;
      const CellIndex c(static_cast<int>(std::floor((rx + r * std::cos(a)) / 0.2)),
                        static_cast<int>(std::floor((ry + r * std::sin(a)) / 0.2)),
                        scene.rng() % 14);
      if (round % 2) {
        scene.randomValues(c);
      } else {
        scene.randomCell(c);
      }
    }
    const bool safety_changed = round % 4 == 3;
    if (safety_changed) {
      scene.box_x = scene.rng() % 10;
      safety = scene.safety();
    }
    VsfUpdateStats stats;
    incremental.update(scene.info, scene.info.takeChanged(), safety, safety_changed, &stats);
    rescored += stats.positions_rescored;
    recast += stats.positions_recast;
    ViewScoringField fresh{VsfConfig()};
    fresh.recomputeAll(scene.info, safety);
    ExpectSameField(incremental, fresh);
    // No changes: nothing to do, nothing changes.
    incremental.update(scene.info, scene.info.takeChanged(), safety, false, &stats);
    EXPECT_EQ(stats.positions_rescored, 0u);
  }
  std::printf("[ info ] 12 rounds: %zu positions rescored (%zu cast again) of %zu\n", rescored,
              recast, 12 * incremental.positions().size());
  EXPECT_LT(recast, rescored);  // both paths were taken
  // The direct per-view traversal agrees with the panorama (summation order aside).
  for (const PositionIndex& p : incremental.positions()) {
    if ((p.x + p.y) % 5) continue;
    for (int bin = 0; bin < 36; bin += 7) {
      double v = 0.0;
      const double g = incremental.computeViewGain(scene.info, incremental.centerOf(p),
                                                   incremental.azimuthOfBin(bin), &v);
      EXPECT_NEAR(g, incremental.gain(p, bin), 1e-4 * (1.0 + g));
      EXPECT_NEAR(v, incremental.frontierVisibility(p, bin), 1e-6);
    }
  }
}

TEST(ViewScoringField, ScoreForms) {
  VsfConfig c;
  c.movement_sigma_m = 4.0;
  ViewScoringField multiply(c);
  EXPECT_NEAR(multiply.score(10.0, 4.0), 10.0 * std::exp(-0.5), 1e-12);  // 6.0653
  EXPECT_EQ(multiply.score(10.0, 0.0), 10.0);
  EXPECT_EQ(multiply.score(10.0, std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(multiply.score(10.0, std::nan("")), 0.0);
  c.movement = MovementForm::kDivide;
  ViewScoringField divide(c);
  EXPECT_NEAR(divide.score(10.0, 4.0), 10.0 * std::exp(0.5), 1e-12);
  EXPECT_TRUE(std::isfinite(divide.score(10.0, 1000.0)));
  EXPECT_EQ(divide.score(10.0, std::numeric_limits<double>::infinity()), 0.0);
  c.movement = MovementForm::kNone;
  EXPECT_EQ(ViewScoringField(c).score(10.0, 4.0), 10.0);
}

TEST(ViewScoringField, IndexingAndBins) {
  ViewScoringField field{VsfConfig()};
  EXPECT_EQ(field.positionOf(-0.1, 0.79).x, -1);
  EXPECT_EQ(field.positionOf(-0.1, 0.79).y, 1);
  EXPECT_TRUE(field.centerOf(PositionIndex{-1, 1}).isApprox(Eigen::Vector2d(-0.2, 0.6)));
  EXPECT_NEAR(field.azimuthOfBin(9), kPi / 2, 1e-12);
  EXPECT_NEAR(field.azimuthOfBin(18), kPi, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(field.azimuthOfBin(27), -kPi / 2, 1e-12);
  EXPECT_EQ(field.binOfAzimuth(-kPi / 2), 27);
  EXPECT_EQ(field.binOfAzimuth(-kPi), 18);
  EXPECT_EQ(field.binOfAzimuth(2 * kPi - 0.01), 0);
  EXPECT_EQ(field.gain(PositionIndex{0, 0}, 0), 0.0);  // nothing computed yet
}

// A 150 m^2 house (15 x 10 m, four rooms): times of a full recompute and of a typical step whose
// changes lie within 4.5 m of the robot. Printed, never asserted; the results are compared.
TEST(ViewScoringField, HouseTimings) {
  auto wall = [](double x, double y) {
    const bool outer = x < 0.1 || y < 0.1 || x > 14.9 || y > 9.9;
    const bool inner_x =
        std::abs(x - 7.5) < 0.05 && std::abs(y - 2.5) > 0.5 && std::abs(y - 7.5) > 0.5;
    const bool inner_y =
        std::abs(y - 5.0) < 0.05 && std::abs(x - 3.5) > 0.5 && std::abs(x - 11.5) > 0.5;
    return outer || inner_x || inner_y;
  };
  const SafetyMap safety = MakeSafety(-0.2, -0.2, 15.2, 10.2, wall);
  InfoGrid info;
  std::mt19937 rng(99);
  for (int x = 0; x < 75; ++x) {
    for (int y = 0; y < 50; ++y) {
      const double cx = (x + 0.5) * 0.2, cy = (y + 0.5) * 0.2;
      bool is_wall = false;
      for (double dx : {-0.08, 0.0, 0.08}) {
        for (double dy : {-0.08, 0.0, 0.08}) is_wall = is_wall || wall(cx + dx, cy + dy);
      }
      for (int z = 0; z <= 13; ++z) {
        if (z == 0 || is_wall) {
          Opaque(&info, CellIndex(x, y, z));
        } else if (rng() % 4) {
          info.setGeometry(CellIndex(x, y, z), 64, 0, rng() % 2, 0.01f * (rng() % 10));
          if (rng() % 20 == 0) info.setSemantic(CellIndex(x, y, z), 0.5f * (rng() % 10));
        }
      }
    }
  }
  info.takeChanged();
  ViewScoringField field{VsfConfig()};
  VsfUpdateStats full;
  field.recomputeAll(info, safety, &full);
  // A step: the robot at (3, 3) saw 400 cells of its frustum (1 to 4.5 m ahead along +x).
  for (int i = 0; i < 400; ++i) {
    const double r = 1.0 + (rng() % 350) * 0.01, a = ((rng() % 100) - 50) * 0.01;
    const CellIndex c(static_cast<int>((3.0 + r * std::cos(a)) / 0.2),
                      static_cast<int>((3.0 + r * std::sin(a)) / 0.2), 1 + rng() % 12);
    info.setGeometry(c, 64, 0, 0, 0.001f * (rng() % 10));
    info.setSemantic(c, 0.1f * (rng() % 10));
  }
  const std::vector<CellIndex> changed = info.takeChanged();
  VsfUpdateStats step;
  field.update(info, changed, safety, false, &step);
  std::printf(
      "[ info ] house: recomputeAll %zu positions %.1f ms; step with %zu changed cells: "
      "%zu rescored (%zu cast again) in %.1f ms\n",
      full.positions_total, full.update_ms, changed.size(), step.positions_rescored,
      step.positions_recast, step.update_ms);
  ViewScoringField fresh{VsfConfig()};
  fresh.recomputeAll(info, safety);
  ExpectSameField(field, fresh);
}

}  // namespace
}  // namespace asu::planner
