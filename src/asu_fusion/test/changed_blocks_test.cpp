// The changed blocks an integration reports are exactly the blocks whose voxels changed, agree
// with a brute-force projection of every voxel, and cover every voxel within the truncation of
// the surface it sees (pixel by pixel and with tiles).
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "asu_fusion/tsdf_integrator.h"
#include "synthetic_scene.h"

namespace asu::fusion {
namespace {

using testing::Box;
using testing::LookAt;
using testing::Plane;
using testing::RenderDepth;
using testing::SmallCamera;

using BlockSet = std::set<BlockIndex, BlockIndexLess>;
using Snapshot = std::map<BlockIndex, TsdfBlock, BlockIndexLess>;

Snapshot Take(const TsdfVolume& volume) {
  Snapshot s;
  for (const auto& entry : volume.blocks()) s.emplace(entry.first, *entry.second);
  return s;
}

enum class Update { kNo, kYes, kAmbiguous };

// Whether the integrator must update the voxel with this centre, computed in double precision;
// ambiguous within a hair of a pixel boundary or of the truncation limit (float vs double).
Update BruteForce(const Eigen::Vector3d& centre_map, const PinholeCamera& cam,
                  const Isometry3d& T_optical_map, const std::vector<float>& depth,
                  const TsdfConfig& config) {
  const Eigen::Vector3d p = T_optical_map * centre_map;
  if (p.z() <= 1e-6) return Update::kNo;
  const double u = cam.fx_px * p.x() / p.z() + cam.cx_px;
  const double v = cam.fy_px * p.y() / p.z() + cam.cy_px;
  auto near_boundary = [](double x) {
    const double f = x + 0.5 - std::floor(x + 0.5);
    return f < 1e-3 || f > 1.0 - 1e-3;
  };
  const bool ambiguous_pixel = near_boundary(u) || near_boundary(v);
  const int iu = static_cast<int>(std::floor(u + 0.5)), iv = static_cast<int>(std::floor(v + 0.5));
  if (iu < 0 || iv < 0 || iu >= cam.width_px || iv >= cam.height_px) {
    return ambiguous_pixel ? Update::kAmbiguous : Update::kNo;
  }
  const float d = depth[iv * cam.width_px + iu];
  if (!(d >= config.min_depth_m && d <= config.max_depth_m)) {
    return ambiguous_pixel ? Update::kAmbiguous : Update::kNo;
  }
  const double sdf = d - p.z();
  if (ambiguous_pixel || std::abs(sdf + config.truncation_distance_m) < 1e-4)
    return Update::kAmbiguous;
  return sdf >= -config.truncation_distance_m ? Update::kYes : Update::kNo;
}

// Six frames of a floor, a box and a wall from a moving, turning camera (so later frames touch
// old blocks and new ones, and the box edges make depth edges).
void CheckSequence(const PinholeCamera& cam, const TsdfConfig& volume_config) {
  TsdfVolume volume(volume_config);
  const TsdfConfig& config = volume.config();
  const double trunc = config.truncation_distance_m;
  const Plane floor{Eigen::Vector3d::UnitZ(), 0.013};
  const Box box{{2.0, -0.31, 0.013}, {2.6, 0.37, 0.77}};
  const Plane wall{Eigen::Vector3d::UnitX(), 3.52};
  TsdfIntegrator integrator;
  for (int f = 0; f < 6; ++f) {
    const Isometry3d T = LookAt({0.3 * f, -1.0 + 0.2 * f, 1.2}, {2.3, 0.4 * f - 1.0, 0.4});
    const std::vector<float> depth = RenderDepth(cam, T, floor, box, wall);
    const Snapshot before = Take(volume);
    IntegrationResult r;
    ASSERT_TRUE(
        integrator
            .integrate({cam.width_px, cam.height_px, depth.data()}, nullptr, cam, T, &volume, &r)
            .ok());
    // Sorted and unique.
    for (std::size_t i = 1; i < r.changed_blocks.size(); ++i) {
      ASSERT_TRUE(BlockIndexLess()(r.changed_blocks[i - 1], r.changed_blocks[i]));
    }
    const BlockSet reported(r.changed_blocks.begin(), r.changed_blocks.end());
    // (1) Against the data: a block changed iff it is new or differs from before.
    BlockSet differs;
    for (const auto& entry : volume.blocks()) {
      auto it = before.find(entry.first);
      if (it == before.end() || !(it->second == *entry.second)) differs.insert(entry.first);
    }
    EXPECT_EQ(reported, differs) << "frame " << f;
    // Every allocated block holds observed voxels (untouched new blocks are freed).
    for (const auto& entry : volume.blocks()) {
      bool any = false;
      for (float w : entry.second->weight) any = any || w > 0.0f;
      EXPECT_TRUE(any);
    }
    // (2) Every reported block has a voxel that the brute-force projection may update.
    const Isometry3d T_optical_map = T.inverse();
    const int s = config.block_size_voxels;
    BlockSet may;
    for (const auto& entry : volume.blocks()) {
      for (int i = 0; i < s * s * s; ++i) {
        const VoxelIndex vi = entry.first * s + VoxelIndex(i % s, (i / s) % s, i / (s * s));
        const Update u =
            BruteForce(VoxelCenter(vi, config.voxel_size_m), cam, T_optical_map, depth, config);
        if (u != Update::kNo) may.insert(entry.first);
      }
    }
    for (const BlockIndex& b : reported) EXPECT_TRUE(may.count(b)) << b.transpose();
    // (3) Every block holding a voxel within the truncation of the depth it sees (brute force)
    // was a candidate, and so is reported: the guarantee of band_candidates.h.
    int band_voxels = 0;
    for (int x = -10; x < 80; ++x) {
      for (int y = -40; y < 40; ++y) {
        for (int z = -4; z < 30; ++z) {
          const Eigen::Vector3d c = VoxelCenter(VoxelIndex(x, y, z), config.voxel_size_m);
          if (BruteForce(c, cam, T_optical_map, depth, config) != Update::kYes) continue;
          const Eigen::Vector3d p = T_optical_map * c;
          const double u = cam.fx_px * p.x() / p.z() + cam.cx_px;
          const double v = cam.fy_px * p.y() / p.z() + cam.cy_px;
          const float d = depth[static_cast<int>(std::floor(v + 0.5)) * cam.width_px +
                                static_cast<int>(std::floor(u + 0.5))];
          if (std::abs(d - p.z()) > trunc) continue;
          ++band_voxels;
          const BlockIndex b = BlockIndexOf(VoxelIndex(x, y, z), s);
          EXPECT_TRUE(reported.count(b)) << "band voxel " << x << " " << y << " " << z;
        }
      }
    }
    EXPECT_GT(band_voxels, 1000);
  }
}

TEST(ChangedBlocks, ExactlyTheBlocksWhoseVoxelsChangedPixelByPixel) {
  const PinholeCamera cam = SmallCamera();
  ASSERT_EQ(BandTileSizePx(cam, TsdfConfig{}), 1);
  CheckSequence(cam, TsdfConfig{});
}

TEST(ChangedBlocks, ExactlyTheBlocksWhoseVoxelsChangedWithTiles) {
  const PinholeCamera kinect;  // 640 x 480, f = 525: 3 x 3 pixel tiles at 0.05 m
  ASSERT_EQ(BandTileSizePx(kinect, TsdfConfig{}), 3);
  EXPECT_EQ(BandTileSizePx(kinect, TsdfConfig::ForVoxelSize(0.02)), 1);
  CheckSequence(kinect, TsdfConfig{});
}

TEST(ChangedBlocks, ExactlyTheBlocksWhoseVoxelsChangedWithLongBands) {
  // A truncation longer than a block: many bands cross several blocks and take the walk.
  const PinholeCamera kinect;
  TsdfConfig config;
  config.truncation_distance_m = 0.6;
  ASSERT_EQ(BandTileSizePx(kinect, config), 2);
  CheckSequence(kinect, config);
}

}  // namespace
}  // namespace asu::fusion
