#include "asu_recordings/intrinsics_io.h"

#include <gtest/gtest.h>

#include "test_dir.h"

namespace asu::recordings {
namespace {

TEST(Open3dIntrinsics, RoundTripAndOpen3dsOwnLayout) {
  testing::TempDir dir;
  PinholeCamera c;
  c.fx_px = 585.0;
  c.cy_px = 240.0;
  ASSERT_TRUE(WriteOpen3dIntrinsics(dir / "i.json", c).ok());
  PinholeCamera r;
  r.fx_px = 1.0;
  ASSERT_TRUE(ReadOpen3dIntrinsics(dir / "i.json", &r).ok());
  EXPECT_DOUBLE_EQ(r.fx_px, 585.0);
  EXPECT_DOUBLE_EQ(r.cy_px, 240.0);
  // As Open3D writes it (column-major, extra keys).
  testing::WriteText(
      dir / "o.json",
      "{\"width\": 320, \"height\": 240, \"intrinsic_matrix\": [260.0, 0.0, 0.0, 0.0, "
      "261.0, 0.0, 160.5, 120.5, 1.0], \"name\": \"x\"}");
  ASSERT_TRUE(ReadOpen3dIntrinsics(dir / "o.json", &r).ok());
  EXPECT_EQ(r.width_px, 320);
  EXPECT_DOUBLE_EQ(r.fy_px, 261.0);
  EXPECT_DOUBLE_EQ(r.cx_px, 160.5);
}

TEST(Open3dIntrinsics, BadFilesNameTheFile) {
  testing::TempDir dir;
  PinholeCamera r;
  testing::WriteText(dir / "a.json",
                     "{\"width\": 640, \"height\": 480, \"intrinsic_matrix\": [1, 2]}");
  Status s = ReadOpen3dIntrinsics(dir / "a.json", &r);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir / "a.json"), std::string::npos) << s.message();
  testing::WriteText(dir / "b.json", "{\"width\": 640,");
  EXPECT_FALSE(ReadOpen3dIntrinsics(dir / "b.json", &r).ok());
  testing::WriteText(
      dir / "c.json",
      "{\"width\": 640, \"height\": 480, \"intrinsic_matrix\": [-5, 0, 0, 0, 5, 0, 1, 1, 1]}");
  EXPECT_FALSE(ReadOpen3dIntrinsics(dir / "c.json", &r).ok());
  EXPECT_FALSE(ReadOpen3dIntrinsics(dir / "none.json", &r).ok());
  EXPECT_DOUBLE_EQ(r.fx_px, 525.0);  // unchanged
}

}  // namespace
}  // namespace asu::recordings
