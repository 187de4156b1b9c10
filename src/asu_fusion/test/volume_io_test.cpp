// Volume files: an exact round trip, and every kind of damage reported with the file name while
// the current volume stays as it was.
#include "asu_fusion/volume_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "asu_fusion/tsdf_integrator.h"
#include "synthetic_scene.h"

namespace asu::fusion {
namespace {

using testing::Box;
using testing::LookAt;
using testing::Plane;
using testing::RenderDepth;
using testing::SmallCamera;

std::string TempPath(const std::string& name) {
  return "/tmp/asu_fusion_test_" + std::to_string(getpid()) + "_" + name;
}

std::vector<char> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteAll(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void FillScene(TsdfVolume* volume) {
  const PinholeCamera cam = SmallCamera();
  const Plane floor{Eigen::Vector3d::UnitZ(), 0.013};
  const Box box{{2.0, -0.31, 0.013}, {2.6, 0.37, 0.77}};
  TsdfIntegrator integrator;
  for (int f = 0; f < 3; ++f) {
    const Isometry3d T = LookAt({0.3 * f, -1.0, 1.2}, {2.3, 0.03, 0.4});
    const std::vector<float> depth = RenderDepth(cam, T, floor, box);
    std::vector<std::uint8_t> rgb(3 * depth.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 13 + f);
    const ColorImageView color{cam.width_px, cam.height_px, rgb.data()};
    IntegrationResult r;
    ASSERT_TRUE(
        integrator
            .integrate({cam.width_px, cam.height_px, depth.data()}, &color, cam, T, volume, &r)
            .ok());
  }
}

TEST(VolumeIo, RoundTripIsExact) {
  TsdfVolume volume(TsdfConfig{});
  FillScene(&volume);
  ASSERT_GT(volume.numBlocks(), 10u);
  const std::string path = TempPath("roundtrip.tsdf");
  ASSERT_TRUE(SaveVolume(volume, path).ok());
  TsdfVolume loaded(TsdfConfig{});
  const Status s = LoadVolume(path, &loaded);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_TRUE(loaded == volume);
  // And a second save gives the same bytes (deterministic order).
  const std::string again = TempPath("roundtrip2.tsdf");
  ASSERT_TRUE(SaveVolume(loaded, again).ok());
  EXPECT_EQ(ReadAll(path), ReadAll(again));
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(VolumeIo, DamagedFilesAreRejectedAndTheVolumeStays) {
  TsdfVolume source(TsdfConfig{});
  FillScene(&source);
  const std::string good = TempPath("good.tsdf");
  ASSERT_TRUE(SaveVolume(source, good).ok());
  const std::vector<char> bytes = ReadAll(good);

  // The volume that must survive every failed load: a different, smaller one.
  TsdfVolume current(TsdfConfig{});
  current.allocateBlock(BlockIndex(5, 5, 5))->weight[0] = 3.0f;
  auto expect_rejected = [&](const std::vector<char>& content, const std::string& expected_words) {
    const std::string path = TempPath("bad.tsdf");
    WriteAll(path, content);
    const Status s = LoadVolume(path, &current);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(expected_words), std::string::npos) << s.message();
    ASSERT_EQ(current.numBlocks(), 1u);
    EXPECT_EQ(current.findBlock(BlockIndex(5, 5, 5))->weight[0], 3.0f);
    std::remove(path.c_str());
  };
  expect_rejected({}, "bad magic");
  expect_rejected(std::vector<char>(bytes.begin(), bytes.begin() + 5), "bad magic");
  std::vector<char> v = bytes;
  v[0] = 'X';
  expect_rejected(v, "bad magic");
  v = bytes;
  v[8] = 2;  // version
  expect_rejected(v, "version 2");
  expect_rejected(std::vector<char>(bytes.begin(), bytes.begin() + 20), "truncated");
  expect_rejected(std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2), "truncated");
  expect_rejected(std::vector<char>(bytes.begin(), bytes.end() - 1), "truncated");
  v = bytes;
  v.push_back(0);
  expect_rejected(v, "unexpected bytes");
  v = bytes;
  v[bytes.size() / 2] ^= 0x40;  // a flipped bit inside the block data
  expect_rejected(v, "checksum");
  // Another grid.
  TsdfVolume fine(TsdfConfig::ForVoxelSize(0.02));
  fine.allocateBlock(BlockIndex(0, 0, 0))->weight[0] = 1.0f;
  const std::string fine_path = TempPath("fine.tsdf");
  ASSERT_TRUE(SaveVolume(fine, fine_path).ok());
  expect_rejected(ReadAll(fine_path), "voxel size 0.02");
  std::remove(fine_path.c_str());
  // A missing file.
  const Status s = LoadVolume(TempPath("does_not_exist.tsdf"), &current);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("does_not_exist.tsdf"), std::string::npos);
  // More blocks than the volume may hold.
  TsdfConfig small;
  small.max_blocks = 3;
  TsdfVolume limited(small);
  const Status too_many = LoadVolume(good, &limited);
  EXPECT_FALSE(too_many.ok());
  EXPECT_NE(too_many.message().find("max_blocks"), std::string::npos) << too_many.message();
  EXPECT_EQ(limited.numBlocks(), 0u);
  std::remove(good.c_str());
}

TEST(VolumeIo, SaveToAnUnwritablePlaceFailsWithItsName) {
  TsdfVolume volume(TsdfConfig{});
  const Status s = SaveVolume(volume, "/nonexistent_dir/volume.tsdf");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent_dir/volume.tsdf"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace asu::fusion
