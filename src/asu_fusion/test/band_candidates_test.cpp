// The candidate blocks of single bands equal the blocks a dense sampling of the band visits:
// straight bands, bands crossing one block edge (decided by the crossing order) and long bands
// (the DDA walk), from random poses.
#include "asu_fusion/band_candidates.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <set>

namespace asu::fusion {
namespace {

TEST(BandCandidates, SingleBandsCrossExactlyTheSampledBlocks) {
  PinholeCamera one_pixel;  // a single ray: the optical axis
  one_pixel.width_px = one_pixel.height_px = 1;
  one_pixel.fx_px = one_pixel.fy_px = 1.0;
  one_pixel.cx_px = one_pixel.cy_px = 0.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), depth(0.6, 4.4);
  BandCandidates candidates;
  int equal = 0, trials = 0, edge_cases = 0, long_cases = 0;
  for (double truncation_m : {0.15, 0.5, 1.3}) {
    TsdfConfig config;
    config.truncation_distance_m = truncation_m;
    ASSERT_EQ(BandTileSizePx(one_pixel, config), 1);
    const double block_m = config.blockSizeM();
    for (int n = 0; n < 3000; ++n, ++trials) {
      const Eigen::Quaterniond q =
          Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
      const Isometry3d T = MakeIsometry(Vector3d(unit(rng), unit(rng), unit(rng)) * 3.0, q);
      const float d = static_cast<float>(depth(rng));
      PixelCounts counts;
      candidates.collect(&d, one_pixel, T, config, &counts);
      ASSERT_EQ(counts.used, 1u);
      const std::set<std::uint64_t> got(candidates.keys().begin(), candidates.keys().end());
      std::set<std::uint64_t> sampled;
      const Vector3d axis = T.linear().col(2);
      const double z0 = std::max(d - truncation_m, 1e-3), z1 = d + truncation_m;
      for (double z = z0; z <= z1; z += 1e-4) {
        const Vector3d p = (T.translation() + z * axis) / block_m;
        sampled.insert(PackBlockIndex(static_cast<int>(std::floor(p.x())),
                                      static_cast<int>(std::floor(p.y())),
                                      static_cast<int>(std::floor(p.z()))));
      }
      // Every sampled block is a candidate; the sets are equal unless the band grazes a block
      // edge closer than the sampling step.
      for (std::uint64_t key : sampled) ASSERT_TRUE(got.count(key)) << "trial " << trials;
      ASSERT_LE(got.size(), sampled.size() + 2) << "trial " << trials;
      equal += got == sampled ? 1 : 0;
      Eigen::Vector3i a = ((T.translation() + z0 * axis) / block_m).array().floor().cast<int>();
      Eigen::Vector3i b = ((T.translation() + z1 * axis) / block_m).array().floor().cast<int>();
      const Eigen::Vector3i diff = (b - a).cwiseAbs();
      edge_cases += (diff.sum() == 2 && diff.maxCoeff() == 1) ? 1 : 0;
      long_cases += diff.sum() > 2 ? 1 : 0;
    }
  }
  EXPECT_GE(equal, trials - 5);
  EXPECT_GT(edge_cases, 300);  // the three kinds of band all occurred
  EXPECT_GT(long_cases, 300);
}

TEST(BandCandidates, CountsPixelsByKind) {
  PinholeCamera cam;
  cam.width_px = 4;
  cam.height_px = 1;
  cam.cx_px = 1.5;
  cam.cy_px = 0.0;
  const float depth[4] = {std::numeric_limits<float>::quiet_NaN(), 0.2f, 2.0f, -1.0f};
  BandCandidates candidates;
  PixelCounts counts;
  candidates.collect(depth, cam, Isometry3d::Identity(), TsdfConfig{}, &counts);
  EXPECT_EQ(counts.invalid, 2u);
  EXPECT_EQ(counts.out_of_range, 1u);
  EXPECT_EQ(counts.used, 1u);
  EXPECT_FALSE(candidates.keys().empty());
}

}  // namespace
}  // namespace asu::fusion
