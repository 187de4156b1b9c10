#include "asu_core/transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "asu_core/pinhole_camera.h"

namespace asu {

TEST(Transform, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-12);
}

TEST(Transform, OpticalFrameLooksAlongBodyX) {
  const Isometry3d T_body_optical = OpticalFromBodyRotation();
  EXPECT_TRUE((T_body_optical.linear() * Vector3d::UnitZ()).isApprox(Vector3d::UnitX()));
  EXPECT_TRUE((T_body_optical.linear() * Vector3d::UnitX()).isApprox(-Vector3d::UnitY()));
  EXPECT_TRUE((T_body_optical.linear() * Vector3d::UnitY()).isApprox(-Vector3d::UnitZ()));
}

TEST(Transform, RpyComposesLikeSdf) {
  const Isometry3d T = MakeIsometryRpy(Vector3d(1, 2, 3), 0, 0, M_PI / 2);
  EXPECT_TRUE((T * Vector3d(1, 0, 0)).isApprox(Vector3d(1, 3, 3)));
  EXPECT_NEAR(YawOf(T), M_PI / 2, 1e-12);
}

TEST(PinholeCamera, ProjectBackProjectRoundTrip) {
  PinholeCamera cam;
  ASSERT_TRUE(cam.validate().ok());
  const Eigen::Vector3d p(0.3, -0.2, 2.0);
  double u = 0, v = 0;
  ASSERT_TRUE(cam.project(p, &u, &v));
  EXPECT_TRUE(cam.backProject(u, v, 2.0).isApprox(p));
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1), &u, &v));
  cam.fx_px = -1;
  EXPECT_FALSE(cam.validate().ok());
}

}  // namespace asu
