#include "asu_planner/panorama_rays.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace asu::planner {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

struct Visit {
  Eigen::Vector3i cell;
  double t_enter, t_exit;
};

std::vector<Visit> Trace(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double cell_m,
                         double range_m) {
  std::vector<Visit> out;
  TraceCells(origin, dir.normalized(), cell_m, range_m,
             [&](const Eigen::Vector3i& c, double t0, double t1) {
               out.push_back({c, t0, t1});
               return true;
             });
  return out;
}

TEST(TraceCells, AxisRayVisitsEachCellWithItsSegment) {
  // 0.2 m cells, origin in the middle of cell (0, 0, 0), along +x for 0.5 m.
  const auto v = Trace(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1, 0, 0), 0.2, 0.5);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].cell, Eigen::Vector3i(0, 0, 0));
  EXPECT_NEAR(v[0].t_exit, 0.1, 1e-12);
  EXPECT_EQ(v[1].cell, Eigen::Vector3i(1, 0, 0));
  EXPECT_NEAR(v[1].t_enter, 0.1, 1e-12);
  EXPECT_NEAR(v[1].t_exit, 0.3, 1e-12);
  EXPECT_EQ(v[2].cell, Eigen::Vector3i(2, 0, 0));
  EXPECT_NEAR(v[2].t_exit, 0.5, 1e-12);  // clamped at the range
}

TEST(TraceCells, NegativeDirectionAndCornersTouchedAreSkipped) {
  // From a cell corner along -x: the cell (0, 0, 0) above the corner is only touched.
  const auto back = Trace(Eigen::Vector3d(0.0, 0.5, 0.5), Eigen::Vector3d(-1, 0, 0), 1.0, 2.5);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].cell, Eigen::Vector3i(-1, 0, 0));
  EXPECT_EQ(back[2].cell, Eigen::Vector3i(-3, 0, 0));
  // The diagonal through cell corners: (1, 0, 0) and (0, 1, 0) are touched at a point, skipped.
  const auto diag = Trace(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1, 1, 0), 1.0, 2.9);
  ASSERT_EQ(diag.size(), 3u);
  EXPECT_EQ(diag[0].cell, Eigen::Vector3i(0, 0, 0));
  EXPECT_EQ(diag[1].cell, Eigen::Vector3i(1, 1, 0));
  EXPECT_EQ(diag[2].cell, Eigen::Vector3i(2, 2, 0));
  EXPECT_NEAR(diag[1].t_enter, std::sqrt(0.5), 1e-9);
}

TEST(TraceCells, VisitCanStopTheRay) {
  int n = 0;
  TraceCells(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0, 0, 1), 1.0, 10.0,
             [&](const Eigen::Vector3i& c, double, double) {
               ++n;
               return c.z() < 3;
             });
  EXPECT_EQ(n, 4);  // z = 0, 1, 2, 3: the visit of z = 3 stops it
}

TEST(FineAzimuth, BinsAndWindows) {
  EXPECT_EQ(FineAzimuthBinOf(0.0), 0);
  EXPECT_EQ(FineAzimuthBinOf(0.5 * kDeg), 0);
  EXPECT_EQ(FineAzimuthBinOf(-0.5 * kDeg), 359);
  EXPECT_EQ(FineAzimuthBinOf(kPi), 180);
  EXPECT_EQ(FineAzimuthBinOf(2 * kPi + 10.5 * kDeg), 10);
  // Kinect half field of view 30.68 deg around 0: bin centres -30.5 .. 30.5 deg.
  EXPECT_EQ(FineAzimuthWindow(0.0, 0.5354), std::make_pair(-31, 62));
  EXPECT_EQ(FineAzimuthWindow(90 * kDeg, 0.5354), std::make_pair(59, 62));
  EXPECT_EQ(FineAzimuthWindow(1.0, kPi), std::make_pair(0, 360));
  std::vector<double> fine(360, 0.0);
  fine[359] = 1.0, fine[0] = 2.0, fine[30] = 4.0, fine[31] = 8.0, fine[328] = 16.0,
  fine[329] = 32.0;
  EXPECT_DOUBLE_EQ(FineWindowSum(fine, FineAzimuthWindow(0.0, 0.5354)), 1 + 2 + 4 + 32);
}

TEST(PanoramaDirections, CoverTheCircleAndTheVerticalFov) {
  const auto dirs = PanoramaDirections(2 * kDeg, 0.8483, 12);
  ASSERT_EQ(dirs.size(), 180u * 12u);
  double max_el = -1, min_el = 1;
  for (const Eigen::Vector3d& d : dirs) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    max_el = std::max(max_el, std::asin(d.z()));
    min_el = std::min(min_el, std::asin(d.z()));
  }
  EXPECT_NEAR(max_el, 0.8483 * (0.5 - 0.5 / 12), 1e-9);  // centres of the 12 slices
  EXPECT_NEAR(min_el, -max_el, 1e-12);
  EXPECT_NEAR(std::atan2(dirs[12].y(), dirs[12].x()), 2 * kDeg, 1e-12);  // azimuth-major
}

// Walking the tree (jumping over the subtree of every opaque cell) counts exactly the cells the
// rays count one by one, for random opaque cells, min range and z band.
TEST(PanoramaTree, WalkEqualsTracingEveryRay) {
  const auto dirs = PanoramaDirections(4 * kDeg, 0.8483, 6);
  const Eigen::Vector3d offset(0.0, 0.25, 0.5);
  const PanoramaTree tree = BuildPanoramaTree(offset, dirs, 0.2, 0.5, 3.0, -5, 8);
  EXPECT_LT(tree.cell.size(), tree.ray_steps);  // rays share their first cells
  EXPECT_FALSE(tree.near.empty());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::set<std::tuple<int, int, int>> opaque;
    for (int i = 0; i < 300; ++i) {
      opaque.emplace(int(rng() % 31) - 15, int(rng() % 31) - 15, int(rng() % 14) - 5);
    }
    auto is_opaque = [&](const Eigen::Vector3i& c) {
      return opaque.count(std::make_tuple(c.x(), c.y(), c.z())) > 0;
    };
    std::set<std::tuple<int, int, int>> walked;
    for (std::uint32_t i = 0; i < tree.cell.size();) {
      const Eigen::Vector3i& c = tree.cell[i];
      if (tree.counted[i]) walked.emplace(c.x(), c.y(), c.z());
      i = is_opaque(c) ? tree.skip[i] : i + 1;
    }
    std::set<std::tuple<int, int, int>> traced;
    for (const Eigen::Vector3i& c : TracePanorama(offset, dirs, 0.2, 0.5, 3.0, -5, 8, is_opaque)) {
      traced.emplace(c.x(), c.y(), c.z());
    }
    EXPECT_EQ(walked, traced) << "trial " << trial;
    EXPECT_GT(traced.size(), 100u);
  }
  // Fine bins are the azimuths of the cell centres from the camera.
  for (std::size_t i = 0; i < tree.cell.size(); i += 97) {
    const Eigen::Vector3i& c = tree.cell[i];
    EXPECT_EQ(tree.fine_bin[i],
              FineAzimuthBinOf(std::atan2(c.y() + 0.5 - offset.y(), c.x() + 0.5 - offset.x())));
  }
}

}  // namespace
}  // namespace asu::planner
