#include "asu_occupancy/octomap_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "asu_occupancy/occupancy_map.h"
#include "same_occupancy.h"
#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

std::unique_ptr<OccupancyMap> SomeMap() {
  auto map = std::make_unique<OccupancyMap>(OccupancyConfig());
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-2.0, -2.0, 0.0), Eigen::Vector3d(2.0, 2.0, 2.6)},
      {Eigen::Vector3d(0.5, -0.3, 0.0), Eigen::Vector3d(1.0, 0.4, 0.8)}};
  for (int i = 0; i < 3; ++i) {
    const Isometry3d T =
        test::LookAt(Eigen::Vector3d(-1.0, -0.5 + 0.4 * i, 1.0), Eigen::Vector3d(1.0, 0.0, 0.4));
    EXPECT_TRUE(map->insertFrame(test::RenderBoxes(test::SmallCamera(), T, scene).view(), T).ok());
  }
  return map;
}

std::string TempPath(const std::string& name) {
  return "/tmp/asu_occupancy_test_" + std::to_string(getpid()) + "_" + name;
}

TEST(OctomapIo, BinaryStreamRoundTripKeepsEveryVoxelClass) {
  const auto map = SomeMap();
  const std::vector<signed char> bytes = SerializeBinary(map->tree());
  ASSERT_GT(bytes.size(), 1000u);
  std::unique_ptr<octomap::OcTree> back;
  ASSERT_TRUE(DeserializeBinary(bytes, 0.05, &back).ok());
  EXPECT_TRUE(test::SameOccupancy(map->tree(), *back));
  // Maximum likelihood: occupied voxels come back at the upper clamp, free at the lower.
  for (auto it = back->begin_leafs(); it != back->end_leafs(); ++it) {
    EXPECT_TRUE(it->getLogOdds() == back->getClampingThresMaxLog() ||
                it->getLogOdds() == back->getClampingThresMinLog());
  }
  // Serialising the copy gives the same bytes.
  EXPECT_EQ(SerializeBinary(*back), bytes);
}

TEST(OctomapIo, MalformedStreamsAreRejected) {
  const std::vector<signed char> bytes = SerializeBinary(SomeMap()->tree());
  std::unique_ptr<octomap::OcTree> back;
  EXPECT_FALSE(DeserializeBinary({bytes.begin(), bytes.end() - 1}, 0.05, &back).ok());
  std::vector<signed char> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(DeserializeBinary(longer, 0.05, &back).ok());
  // All "inner node" bits: would recurse past the tree's depth.
  EXPECT_FALSE(DeserializeBinary(std::vector<signed char>(64, -1), 0.05, &back).ok());
  EXPECT_FALSE(DeserializeBinary(bytes, 0.0, &back).ok());
  EXPECT_EQ(back, nullptr);
  ASSERT_TRUE(DeserializeBinary({}, 0.05, &back).ok());  // the empty tree
  EXPECT_EQ(back->size(), 0u);
}

TEST(OctomapIo, SavedBtFileIsReadable) {
  const auto map = SomeMap();
  const std::string path = TempPath("map.bt");
  ASSERT_TRUE(SaveBinaryFile(map->tree(), path).ok());
  octomap::OcTree read(0.1);
  ASSERT_TRUE(read.readBinary(path));
  EXPECT_DOUBLE_EQ(read.getResolution(), 0.05);
  EXPECT_TRUE(test::SameOccupancy(map->tree(), read));
  EXPECT_FALSE(SaveBinaryFile(map->tree(), "/nonexistent_dir/x.bt").ok());

  // Debian's octomap-tools read it too (when installed).
  const std::string tool = "/usr/bin/convert_octree";
  if (access(tool.c_str(), X_OK) == 0) {
    const std::string out = TempPath("map.ot");
    const std::string cmd = tool + " " + path + " " + out + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream converted(out, std::ios::binary | std::ios::ate);
    EXPECT_TRUE(converted.good());
    EXPECT_GT(converted.tellg(), 1000);
    std::remove(out.c_str());
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace asu::occupancy
