#include "asu_fusion/tsdf_integrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>

namespace asu::fusion {
namespace {

constexpr int kMaxBlockSize = 32;  // TsdfConfig::validate() bounds block_size_voxels
// The running averages divide by w + 1; for whole weights below kReciprocals (all of them unless
// max_weight is larger or not whole) a table replaces the division: in float for the distance,
// in 16-bit fixed point for the colour, which then needs no float conversions. With
// r = round(2^16 / (w + 1)), (c w + o) r + 2^15 < 2^32 and the result stays <= 255.
constexpr int kReciprocals = 256;

struct Reciprocals {
  std::array<float, kReciprocals> real;
  std::array<std::uint32_t, kReciprocals> fixed16;
};

const Reciprocals& ReciprocalTables() {
  static const Reciprocals tables = [] {
    Reciprocals t;
    for (int w = 0; w < kReciprocals; ++w) {
      t.real[w] = 1.0f / (static_cast<float>(w) + 1.0f);
      t.fixed16[w] = static_cast<std::uint32_t>(std::lround(65536.0 / (w + 1)));
    }
    return t;
  }();
  return tables;
}

// Everything the per-voxel loop needs, in single precision and frame-constant.
struct FrameConstants {
  float fx, fy, cx, cy;
  int width_px, height_px;
  float min_depth_m, max_depth_m;
  float truncation_m, max_weight;
  const float* depth_m;
  const std::uint8_t* rgb;  // nullptr: no colour
  const Reciprocals* reciprocals;
  Eigen::Matrix3d R_optical_map;
  Eigen::Vector3d t_optical_map;
  double voxel_size_m;
  int block_size;
};

// Updates every voxel of the block that projects onto a usable depth and is no more than the
// truncation behind it; returns how many were updated.
std::size_t IntegrateBlock(const FrameConstants& f, TsdfBlock* block) {
  const int s = f.block_size;
  const double block_m = f.voxel_size_m * s;
  // Voxel centres of this block in the optical frame: c0 + x*ax + y*ay + z*az. Only the
  // block's first centre is transformed in double precision; the small steps are exact enough
  // in float over one block.
  const Eigen::Vector3d corner_map = block->index.cast<double>() * block_m;
  const Eigen::Vector3d c0d =
      f.R_optical_map * (corner_map + Eigen::Vector3d::Constant(0.5 * f.voxel_size_m)) +
      f.t_optical_map;
  const Eigen::Vector3f c0 = c0d.cast<float>();
  const Eigen::Vector3f ax = (f.R_optical_map.col(0) * f.voxel_size_m).cast<float>();
  const Eigen::Vector3f ay = (f.R_optical_map.col(1) * f.voxel_size_m).cast<float>();
  const Eigen::Vector3f az = (f.R_optical_map.col(2) * f.voxel_size_m).cast<float>();
  const float u_max = static_cast<float>(f.width_px) - 0.5f;
  const float v_max = static_cast<float>(f.height_px) - 0.5f;

  float* tsdf = block->tsdf_m.data();
  float* weight = block->weight.data();
  std::uint8_t* rgb = block->rgb.data();
  std::size_t updated = 0;
  // Two passes per row of voxels: the projection (no memory reads, so the compiler vectorises
  // it), then the depth look-ups and updates. Coordinates are clamped before the integer
  // conversion so that it is defined for every voxel, including those behind the camera.
  float z_row[kMaxBlockSize];
  int pixel_row[kMaxBlockSize];
  int i = 0;
  for (int z = 0; z < s; ++z) {
    for (int y = 0; y < s; ++y) {
      const Eigen::Vector3f row = c0 + static_cast<float>(y) * ay + static_cast<float>(z) * az;
      for (int x = 0; x < s; ++x) {
        const float px = row.x() + static_cast<float>(x) * ax.x();
        const float py = row.y() + static_cast<float>(x) * ax.y();
        const float pz = row.z() + static_cast<float>(x) * ax.z();
        const float inv_z = 1.0f / std::max(pz, 1e-6f);
        const float u = f.fx * px * inv_z + f.cx;
        const float v = f.fy * py * inv_z + f.cy;
        // Bitwise '&' keeps this branch-free (and vectorisable).
        const bool inside = (pz > 1e-6f) & (u >= -0.5f) & (u < u_max) & (v >= -0.5f) & (v < v_max);
        const float uc = std::min(std::max(u, -0.5f), u_max);
        const float vc = std::min(std::max(v, -0.5f), v_max);
        const int pixel = static_cast<int>(vc + 0.5f) * f.width_px + static_cast<int>(uc + 0.5f);
        pixel_row[x] = inside ? pixel : -1;
        z_row[x] = pz;
      }
      for (int x = 0; x < s; ++x, ++i) {
        const int pixel = pixel_row[x];
        if (pixel < 0) continue;
        const float d = f.depth_m[pixel];
        // NaN fails both comparisons, infinities and non-positive values fail one.
        if (!(d >= f.min_depth_m && d <= f.max_depth_m)) continue;
        const float sdf = d - z_row[x];
        if (sdf < -f.truncation_m) continue;
        const float observed = std::min(sdf, f.truncation_m);
        const float w = weight[i];
        const int wi = static_cast<int>(w);
        const bool tabled = wi < kReciprocals && static_cast<float>(wi) == w;
        const float inv_total = tabled ? f.reciprocals->real[wi] : 1.0f / (w + 1.0f);
        tsdf[i] = (tsdf[i] * w + observed) * inv_total;
        weight[i] = std::min(w + 1.0f, f.max_weight);
        if (f.rgb && sdf <= f.truncation_m) {
          const std::uint8_t* c = f.rgb + 3 * pixel;
          std::uint8_t* mine = rgb + 3 * i;
          if (tabled) {
            const std::uint32_t r = f.reciprocals->fixed16[wi];
            const std::uint32_t uw = static_cast<std::uint32_t>(wi);
            for (int k = 0; k < 3; ++k) {
              mine[k] = static_cast<std::uint8_t>(((mine[k] * uw + c[k]) * r + 32768u) >> 16);
            }
          } else {
            for (int k = 0; k < 3; ++k) {
              const float mixed = (static_cast<float>(mine[k]) * w + c[k]) * inv_total;
              mine[k] = static_cast<std::uint8_t>(std::min(mixed + 0.5f, 255.0f));
            }
          }
        }
        ++updated;
      }
    }
  }
  return updated;
}

}  // namespace

TsdfIntegrator::TsdfIntegrator() : candidates_(std::make_unique<BandCandidates>()) {}
TsdfIntegrator::~TsdfIntegrator() = default;

Status TsdfIntegrator::integrate(const DepthImageView& depth, const ColorImageView* color,
                                 const PinholeCamera& camera, const Isometry3d& T_map_optical,
                                 TsdfVolume* volume, IntegrationResult* result) {
  *result = IntegrationResult();
  if (Status s = camera.validate(); !s.ok()) return Status::Error("camera: " + s.message());
  if (depth.width_px != camera.width_px || depth.height_px != camera.height_px || !depth.depth_m) {
    return Status::Error("depth image is " + std::to_string(depth.width_px) + "x" +
                         std::to_string(depth.height_px) + " but the camera is " +
                         std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px));
  }
  if (color &&
      (color->width_px != depth.width_px || color->height_px != depth.height_px || !color->rgb)) {
    return Status::Error("colour image is " + std::to_string(color->width_px) + "x" +
                         std::to_string(color->height_px) + " but the depth image is " +
                         std::to_string(depth.width_px) + "x" + std::to_string(depth.height_px));
  }
  const TsdfConfig& config = volume->config();
  // Block coordinates must stay packable (block_key_set.h) for every point of every band.
  const double max_offset_m = (kMaxBlockCoordinate - 2) * config.blockSizeM() -
                              2.0 * (config.max_depth_m + config.truncation_distance_m);
  if (!T_map_optical.matrix().allFinite() ||
      T_map_optical.translation().cwiseAbs().maxCoeff() > max_offset_m) {
    return Status::Error("camera pose is not finite or farther than " +
                         std::to_string(max_offset_m) + " m from the origin");
  }
  PixelCounts counts;
  candidates_->collect(depth.depth_m, camera, T_map_optical, config, &counts);
  result->pixels_used = counts.used;
  result->pixels_invalid = counts.invalid;
  result->pixels_out_of_range = counts.out_of_range;

  FrameConstants f;
  f.fx = static_cast<float>(camera.fx_px);
  f.fy = static_cast<float>(camera.fy_px);
  f.cx = static_cast<float>(camera.cx_px);
  f.cy = static_cast<float>(camera.cy_px);
  f.width_px = depth.width_px;
  f.height_px = depth.height_px;
  f.min_depth_m = static_cast<float>(config.min_depth_m);
  f.max_depth_m = static_cast<float>(config.max_depth_m);
  f.truncation_m = static_cast<float>(config.truncation_distance_m);
  f.max_weight = static_cast<float>(config.max_weight);
  f.depth_m = depth.depth_m;
  f.rgb = color ? color->rgb : nullptr;
  f.reciprocals = &ReciprocalTables();
  const Isometry3d T_optical_map = T_map_optical.inverse();
  f.R_optical_map = T_optical_map.linear();
  f.t_optical_map = T_optical_map.translation();
  f.voxel_size_m = config.voxel_size_m;
  f.block_size = config.block_size_voxels;

  for (std::uint64_t key : candidates_->keys()) {
    const BlockIndex index = UnpackBlockIndex(key);
    bool created = false;
    TsdfBlock* block = volume->allocateBlock(index, &created);
    if (!block) {
      ++result->blocks_refused;
      continue;
    }
    const std::size_t updated = IntegrateBlock(f, block);
    result->voxels_updated += updated;
    if (updated > 0) {
      result->changed_blocks.push_back(index);
      if (created) ++result->blocks_allocated;
    } else if (created) {
      volume->removeBlock(index);
    }
  }
  std::sort(result->changed_blocks.begin(), result->changed_blocks.end(), BlockIndexLess());
  return Status::Ok();
}

}  // namespace asu::fusion
