#include "asu_core/pinhole_camera.h"

#include <cmath>

namespace asu {

Status PinholeCamera::validate() const {
  if (width_px <= 0 || width_px > 8192) return Status::Error("width_px must be in [1, 8192]");
  if (height_px <= 0 || height_px > 8192) return Status::Error("height_px must be in [1, 8192]");
  if (!(fx_px > 0.0) || !std::isfinite(fx_px)) return Status::Error("fx_px must be positive");
  if (!(fy_px > 0.0) || !std::isfinite(fy_px)) return Status::Error("fy_px must be positive");
  if (!std::isfinite(cx_px) || !std::isfinite(cy_px)) return Status::Error("cx_px/cy_px must be finite");
  return Status::Ok();
}

double PinholeCamera::horizontalFovRad() const { return 2.0 * std::atan(0.5 * width_px / fx_px); }
double PinholeCamera::verticalFovRad() const { return 2.0 * std::atan(0.5 * height_px / fy_px); }

}  // namespace asu
