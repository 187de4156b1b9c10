#include "asu_core/transform.h"

#include <cmath>

namespace asu {

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

Isometry3d OpticalFromBodyRotation() {
  Eigen::Matrix3d R;
  // Columns: optical x (right) = -body y, optical y (down) = -body z, optical z (fwd) = body x.
  R << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  Isometry3d T = Isometry3d::Identity();
  T.linear() = R;
  return T;
}

}  // namespace asu
