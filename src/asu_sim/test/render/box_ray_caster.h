// Test oracle for the renderer: exact ray casting against axis-aligned box parts, and a per-pixel
// comparison of a rendered frame with it. Pixels whose four corners do not all see the same
// instance as their centre lie on an outline, where sampling decides, and are skipped.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "asu_sim/renderer.h"

namespace asu::sim::testing {

inline SceneObject BoxObject(InstanceId instance_id, ClassId class_id, const Vector3d& centre_m,
                             const Vector3d& size_m, const Rgb& rgb = {{200, 100, 50}}) {
  SceneObject object;
  object.instance_id = instance_id;
  object.class_id = class_id;
  object.name = "box_" + std::to_string(instance_id);
  Part part;
  part.shape = ShapeType::kBox;
  part.T_map_part = MakeIsometry(centre_m, Eigen::Quaterniond::Identity());
  part.size_m = size_m;
  part.rgb = rgb;
  object.parts.push_back(part);
  return object;
}

// The optical frame of a camera at position_m with body yaw/pitch/roll (REP-103 body: x forward).
inline Isometry3d CameraPose(const Vector3d& position_m, double yaw_rad = 0.0,
                             double pitch_rad = 0.0, double roll_rad = 0.0) {
  return MakeIsometryRpy(position_m, roll_rad, pitch_rad, yaw_rad) * OpticalFromBodyRotation();
}

struct RayHit {
  double depth_m = std::numeric_limits<double>::infinity();
  InstanceId instance_id = 0;
  ClassId class_id = 0;
};

// The first surface at optical depth >= near_m along the ray through pixel (u, v). The ray
// direction has optical z = 1, so the ray parameter is the depth along the optical axis.
inline RayHit CastRay(const Scene& scene, const PinholeCamera& camera,
                      const Isometry3d& T_map_optical, double u_px, double v_px, double near_m) {
  const Vector3d origin = T_map_optical.translation();
  const Vector3d dir = T_map_optical.linear() * Vector3d((u_px - camera.cx_px) / camera.fx_px,
                                                         (v_px - camera.cy_px) / camera.fy_px, 1.0);
  RayHit best;
  for (const SceneObject& object : scene.objects) {
    for (const Part& part : object.parts) {
      const Vector3d lo = part.T_map_part.translation() - 0.5 * part.size_m;
      const Vector3d hi = part.T_map_part.translation() + 0.5 * part.size_m;
      double t_in = -std::numeric_limits<double>::infinity();
      double t_out = std::numeric_limits<double>::infinity();
      bool miss = false;
      for (int i = 0; i < 3 && !miss; ++i) {
        if (std::abs(dir[i]) < 1e-12) {
          miss = origin[i] < lo[i] || origin[i] > hi[i];
          continue;
        }
        double ta = (lo[i] - origin[i]) / dir[i];
        double tb = (hi[i] - origin[i]) / dir[i];
        if (ta > tb) std::swap(ta, tb);
        t_in = std::max(t_in, ta);
        t_out = std::min(t_out, tb);
      }
      if (miss || t_in > t_out) continue;
      const double t = t_in >= near_m ? t_in : t_out;  // inside or clipped: the far wall shows
      if (t >= near_m && t < best.depth_m) best = RayHit{t, object.instance_id, object.class_id};
    }
  }
  return best;
}

struct FrameCheck {
  int checked = 0;
  int skipped = 0;
  int seen = 0;         // checked pixels that see geometry
  int valid_depth = 0;  // checked pixels with a finite expected depth
  int mismatches = 0;
  double max_depth_error_m = 0.0;
};

// Compares every pixel of a noise-free frame with the ray caster; reports the first few
// mismatches through gtest.
inline FrameCheck CheckAgainstRayCaster(const Scene& scene, const RenderConfig& config,
                                        const Isometry3d& T_map_optical, const RenderedFrame& frame,
                                        double tolerance_m = 1e-3) {
  FrameCheck check;
  const PinholeCamera& cam = config.camera;
  for (int v = 0; v < frame.height_px; ++v) {
    for (int u = 0; u < frame.width_px; ++u) {
      const RayHit hit = CastRay(scene, cam, T_map_optical, u, v, config.near_clip_m);
      bool outline = false;
      for (int k = 0; k < 4 && !outline; ++k) {
        const RayHit corner = CastRay(scene, cam, T_map_optical, u + ((k & 1) ? 0.5 : -0.5),
                                      v + ((k & 2) ? 0.5 : -0.5), config.near_clip_m);
        outline = corner.instance_id != hit.instance_id;
      }
      const bool at_range_limit = std::abs(hit.depth_m - config.min_depth_m) < 1e-4 ||
                                  std::abs(hit.depth_m - config.max_depth_m) < 1e-4;
      if (outline || at_range_limit) {
        ++check.skipped;
        continue;
      }
      ++check.checked;
      const std::size_t i = static_cast<std::size_t>(v) * frame.width_px + u;
      const float depth = frame.depth_m[i];
      const bool expect_valid = hit.instance_id != 0 && hit.depth_m >= config.min_depth_m &&
                                hit.depth_m <= config.max_depth_m;
      bool ok = frame.instance_id[i] == hit.instance_id && frame.class_id[i] == hit.class_id;
      if (hit.instance_id == 0) {
        ok = ok && frame.rgb[3 * i] == 0 && frame.rgb[3 * i + 1] == 0 && frame.rgb[3 * i + 2] == 0;
      } else {
        ++check.seen;
      }
      if (expect_valid) {
        ++check.valid_depth;
        const double error = std::abs(depth - hit.depth_m);
        if (!(error <= tolerance_m)) ok = false;
        if (std::isfinite(error))
          check.max_depth_error_m = std::max(check.max_depth_error_m, error);
      } else if (hit.instance_id != 0 && hit.depth_m < config.min_depth_m) {
        ok = ok && std::isnan(depth);  // too close
      } else {
        ok = ok && depth == INFINITY;  // too far, or nothing (REP-118)
      }
      if (!ok && ++check.mismatches <= 5) {
        ADD_FAILURE() << "pixel (" << u << ", " << v << "): rendered instance "
                      << frame.instance_id[i] << " class " << frame.class_id[i] << " depth "
                      << depth << ", expected instance " << hit.instance_id << " class "
                      << hit.class_id << " depth " << hit.depth_m;
      }
    }
  }
  return check;
}

}  // namespace asu::sim::testing
