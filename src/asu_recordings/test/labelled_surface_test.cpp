#include "asu_recordings/labelled_surface.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_dir.h"

namespace asu::recordings {
namespace {

std::vector<LabelledPoint> SomePoints() {
  std::vector<LabelledPoint> pts;
  for (int i = 0; i < 10; ++i) {
    LabelledPoint p;
    p.x_m = 0.05f * i;
    p.y_m = -1.0f;
    p.z_m = 0.025f;
    p.label = static_cast<ClassId>(i < 6 ? SemanticClass::kFloor : SemanticClass::kChair);
    p.rgb = ClassInfoOf(p.label).rgb;
    p.confidence = 0.5f + 0.05f * i;
    pts.push_back(p);
  }
  return pts;
}

TEST(LabelledSurface, PlyRoundTripAndHeader) {
  testing::TempDir dir;
  const auto pts = SomePoints();
  ASSERT_TRUE(SaveLabelledPly(dir / "s.ply", pts).ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "s.ply.tmp"));
  std::vector<LabelledPoint> read;
  ASSERT_TRUE(LoadLabelledPly(dir / "s.ply", &read).ok());
  ASSERT_EQ(read.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(read[i].x_m, pts[i].x_m);
    EXPECT_EQ(read[i].label, pts[i].label);
    EXPECT_EQ(read[i].rgb, pts[i].rgb);
    EXPECT_EQ(read[i].confidence, pts[i].confidence);
  }
  std::ifstream in(dir / "s.ply");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("property ushort class"), std::string::npos);
  EXPECT_NE(text.find("comment class 6 chair"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(dir / "s.ply"),
            text.find("end_header\n") + 11 + pts.size() * 21);
}

TEST(LabelledSurface, TruncatedOrForeignFileIsAnErrorNamingIt) {
  testing::TempDir dir;
  ASSERT_TRUE(SaveLabelledPly(dir / "s.ply", SomePoints()).ok());
  std::filesystem::resize_file(dir / "s.ply", std::filesystem::file_size(dir / "s.ply") - 5);
  std::vector<LabelledPoint> read;
  Status s = LoadLabelledPly(dir / "s.ply", &read);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("truncated"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(dir / "s.ply"), std::string::npos);
  testing::WriteText(dir / "o.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
  EXPECT_FALSE(LoadLabelledPly(dir / "o.ply", &read).ok());
  EXPECT_FALSE(SaveLabelledPly(dir / "no/such/dir/s.ply", SomePoints()).ok());
}

TEST(LabelledSurface, ClassShares) {
  const auto pts = SomePoints();
  const auto counts = CountClasses(pts);
  EXPECT_EQ(counts[ToId(SemanticClass::kFloor)], 6u);
  EXPECT_EQ(counts[ToId(SemanticClass::kChair)], 4u);
  const std::string json = ClassSharesJson(pts);
  EXPECT_NE(json.find("\"voxels\": 10"), std::string::npos) << json;
  EXPECT_NE(json.find("\"floor\": {\"id\": 2, \"voxels\": 6, \"share\": 0.600000}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"chair\""), std::string::npos);
  EXPECT_EQ(json.find("\"wall\""), std::string::npos);
  EXPECT_EQ(ClassSharesJson({}), "{\n  \"voxels\": 0,\n  \"classes\": {}\n}\n");
}

}  // namespace
}  // namespace asu::recordings
