// VsfConfig and MovementForm of view_scoring_field.h: the field's settings and their checks.
#include <cmath>
#include <string>

#include "asu_planner/view_scoring_field.h"

namespace asu::planner {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Status Bad(const std::string& field, const std::string& why) {
  return Status::Error("VsfConfig." + field + " " + why);
}
bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

const char* MovementFormName(MovementForm form) {
  switch (form) {
    case MovementForm::kMultiply:
      return "multiply";
    case MovementForm::kDivide:
      return "divide";
    case MovementForm::kNone:
      return "none";
  }
  return "?";
}

bool MovementFormFromName(const std::string& name, MovementForm* form) {
  for (MovementForm f : {MovementForm::kMultiply, MovementForm::kDivide, MovementForm::kNone}) {
    if (name == MovementFormName(f)) {
      *form = f;
      return true;
    }
  }
  return false;
}

Status VsfConfig::validate() const {
  if (!Positive(cell_m)) return Bad("cell_m", "must be > 0 m");
  if (azimuth_bins < 1 || azimuth_bins > 3600) return Bad("azimuth_bins", "must be in [1, 3600]");
  if (!std::isfinite(min_z_m) || !std::isfinite(max_z_m) || !(min_z_m < max_z_m)) {
    return Bad("min_z_m", "must be finite and < max_z_m");
  }
  if (!(camera_height_m > min_z_m && camera_height_m < max_z_m)) {
    return Bad("camera_height_m", "must lie within (min_z_m, max_z_m)");
  }
  if (!(horizontal_fov_rad > 0.0 && horizontal_fov_rad <= kTwoPi)) {
    return Bad("horizontal_fov_rad", "must be in (0, 2 pi]");
  }
  if (!(vertical_fov_rad > 0.0 && vertical_fov_rad < kTwoPi / 2)) {
    return Bad("vertical_fov_rad", "must be in (0, pi)");
  }
  if (!(min_range_m >= 0.0)) return Bad("min_range_m", "must be >= 0 m");
  if (!Positive(max_range_m) || !(max_range_m > min_range_m) || max_range_m > 50.0) {
    return Bad("max_range_m", "must be in (min_range_m, 50] m");
  }
  if (opaque_min_occupied < 1) return Bad("opaque_min_occupied", "must be >= 1");
  if (!(azimuth_step_rad >= 0.001 && azimuth_step_rad <= kTwoPi / 2)) {
    return Bad("azimuth_step_rad", "must be in [0.001, pi]");
  }
  if (elevation_rays < 1 || elevation_rays > 1000) {
    return Bad("elevation_rays", "must be in [1, 1000]");
  }
  if (!(frontier_weight >= 0.0) || !std::isfinite(frontier_weight)) {
    return Bad("frontier_weight", "must be >= 0");
  }
  if (!Positive(movement_sigma_m)) return Bad("movement_sigma_m", "must be > 0 m");
  if (Status s = weights.validate(); !s.ok()) {
    return Status::Error("VsfConfig.weights." + s.message());
  }
  return Status::Ok();
}

}  // namespace asu::planner
