#include "asu_ros_common/ros/conversions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::ros_common {
namespace {

TEST(Conversions, CameraInfoRoundTrip) {
  PinholeCamera cam;
  cam.width_px = 320;
  cam.height_px = 240;
  cam.fx_px = 300.5;
  cam.fy_px = 301.25;
  cam.cx_px = 159.5;
  cam.cy_px = 119.0;
  sensor_msgs::CameraInfo msg;
  ToCameraInfo(cam, &msg);
  EXPECT_EQ(msg.distortion_model, "plumb_bob");
  PinholeCamera back;
  ASSERT_TRUE(CameraFromCameraInfo(msg, &back).ok());
  EXPECT_EQ(back.width_px, 320);
  EXPECT_EQ(back.height_px, 240);
  EXPECT_DOUBLE_EQ(back.fx_px, 300.5);
  EXPECT_DOUBLE_EQ(back.fy_px, 301.25);
  EXPECT_DOUBLE_EQ(back.cx_px, 159.5);
  EXPECT_DOUBLE_EQ(back.cy_px, 119.0);
}

TEST(Conversions, InvalidCameraInfoIsRejected) {
  sensor_msgs::CameraInfo msg;
  ToCameraInfo(PinholeCamera(), &msg);
  msg.K[0] = 0.0;
  PinholeCamera cam;
  cam.width_px = 17;
  const Status s = CameraFromCameraInfo(msg, &cam);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("fx_px"), std::string::npos) << s.message();
  EXPECT_EQ(cam.width_px, 17);  // unchanged
}

// A driver's raw (distorted) camera_info is refused with the rectified topics to use; zero
// coefficients, as drivers publish for registered depth, pass.
TEST(Conversions, DistortedCameraInfoIsRefusedNamingTheRectifiedTopics) {
  sensor_msgs::CameraInfo msg;
  ToCameraInfo(PinholeCamera(), &msg);
  msg.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  PinholeCamera cam;
  EXPECT_TRUE(CameraFromCameraInfo(msg, &cam).ok());
  msg.D = {0.12, -0.25, 0.001, 0.0, 0.0};
  cam.width_px = 17;
  const Status s = CameraFromCameraInfo(msg, &cam);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("camera/depth_registered/image_raw"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("aligned_depth_to_color"), std::string::npos) << s.message();
  EXPECT_EQ(cam.width_px, 17);  // unchanged
  msg.D = {std::nan("")};
  EXPECT_FALSE(CameraFromCameraInfo(msg, &cam).ok());
}

TEST(Conversions, TransformRoundTrip) {
  const Isometry3d T = MakeIsometryRpy(Vector3d(1.5, -2.0, 0.25), 0.1, -0.4, 2.9);
  const Isometry3d back = IsometryFromTransformMsg(ToTransformMsg(T));
  EXPECT_TRUE(back.matrix().isApprox(T.matrix(), 1e-12));
}

}  // namespace
}  // namespace asu::ros_common
