#include "asu_planner/info_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::planner {
namespace {

// Default weights: alpha 1, beta 0.3, unknown voxel 0.0512 nats; 4^3 = 64 voxels per cell.
TEST(InfoGrid, InformationOfUnknownAndStoredCells) {
  InfoGrid grid;
  const InfoWeights w;
  EXPECT_DOUBLE_EQ(grid.cellSizeM(), 0.2);
  EXPECT_EQ(grid.cellVolumeVoxels(), 64);
  // Not stored: fully unknown, 0.3 * 64 * 0.0512.
  EXPECT_NEAR(grid.information(CellIndex(3, 4, 5), w), 0.98304, 1e-12);
  EXPECT_EQ(grid.find(CellIndex(3, 4, 5)), nullptr);

  grid.setGeometry(CellIndex(1, 0, 0), 40, 10, 3, 2.0f);
  grid.setSemantic(CellIndex(1, 0, 0), 1.5f);
  // 1.0 * 1.5 + 0.3 * (2.0 + 24 unknown voxels * 0.0512) = 1.5 + 0.3 * 3.2288.
  EXPECT_NEAR(grid.information(CellIndex(1, 0, 0), w), 2.46864, 1e-6);
  InfoWeights semantic_only = w;
  semantic_only.beta = 0.0;
  EXPECT_NEAR(grid.information(CellIndex(1, 0, 0), semantic_only), 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(grid.information(CellIndex(9, 9, 9), semantic_only), 0.0);
}

// A partly known cell without frontier voxels: its unknown voxels are enclosed (inside a wall,
// behind its observed surface) and carry no information.
TEST(InfoGrid, EnclosedUnknownVoxelsCountNothing) {
  InfoGrid grid;
  const InfoWeights w;
  grid.setGeometry(CellIndex(0, 0, 0), 16, 16, 0, 0.5f);  // a wall face, the rest inside
  EXPECT_NEAR(grid.information(CellIndex(0, 0, 0), w), 0.3 * 0.5, 1e-7);
  grid.setGeometry(CellIndex(0, 0, 0), 16, 12, 1, 0.5f);  // a frontier voxel: reachable unknown
  EXPECT_NEAR(grid.information(CellIndex(0, 0, 0), w), 0.3 * (0.5 + 48 * 0.0512), 1e-6);
}

TEST(InfoGrid, TotalCountsKnownInformationOnly) {
  InfoGrid grid;
  InfoWeights w;
  grid.setGeometry(CellIndex(0, 0, 0), 64, 0, 2, 2.0f);
  grid.setSemantic(CellIndex(0, 0, 0), 1.5f);
  grid.setGeometry(CellIndex(-1, 2, 0), 10, 5, 5, 0.5f);
  // 1 * 1.5 + 0.3 * (2.0 + 0.5); unknown space is not counted.
  EXPECT_NEAR(grid.totalKnownInformation(w), 2.25, 1e-9);
  EXPECT_EQ(grid.numFrontierVoxels(), 7u);
  w.alpha = 2.0;
  w.beta = 0.0;
  EXPECT_NEAR(grid.totalKnownInformation(w), 3.0, 1e-9);
}

TEST(InfoGrid, TakeChangedIsSortedUniqueAndOnlyRealChanges) {
  InfoGrid grid;
  grid.setGeometry(CellIndex(2, 0, 0), 5, 0, 0, 0.1f);
  grid.setGeometry(CellIndex(-1, 5, 0), 5, 0, 0, 0.1f);
  grid.setGeometry(CellIndex(2, 0, 0), 6, 0, 0, 0.1f);  // again: listed once
  grid.setSemantic(CellIndex(0, 0, 7), 0.0f);           // nothing stored, nothing changed
  grid.setSemantic(CellIndex(-1, 0, 3), 0.25f);
  ASSERT_TRUE(grid.hasChanges());
  const std::vector<CellIndex> changed = grid.takeChanged();
  ASSERT_EQ(changed.size(), 3u);
  EXPECT_EQ(changed[0], CellIndex(-1, 0, 3));  // (x, y, z) lexicographic
  EXPECT_EQ(changed[1], CellIndex(-1, 5, 0));
  EXPECT_EQ(changed[2], CellIndex(2, 0, 0));
  EXPECT_FALSE(grid.hasChanges());
  EXPECT_TRUE(grid.takeChanged().empty());

  grid.setGeometry(CellIndex(2, 0, 0), 6, 0, 0, 0.1f);  // same values: no change
  grid.setSemantic(CellIndex(-1, 0, 3), 0.25f);
  EXPECT_FALSE(grid.hasChanges());

  // known == 0 without semantics erases the cell (a change); with semantics it stays.
  grid.setGeometry(CellIndex(-1, 5, 0), 0, 0, 0, 0.0f);
  EXPECT_EQ(grid.find(CellIndex(-1, 5, 0)), nullptr);
  grid.setGeometry(CellIndex(-1, 0, 3), 0, 0, 0, 0.0f);  // was only semantic: unchanged
  ASSERT_NE(grid.find(CellIndex(-1, 0, 3)), nullptr);
  EXPECT_EQ(grid.takeChanged(), std::vector<CellIndex>{CellIndex(-1, 5, 0)});
  EXPECT_EQ(grid.cells().size(), 2u);
}

TEST(InfoGrid, ClearSemanticErasesSemanticOnlyCells) {
  InfoGrid grid;
  grid.setGeometry(CellIndex(0, 0, 0), 64, 0, 0, 1.0f);
  grid.setSemantic(CellIndex(0, 0, 0), 2.0f);
  grid.setSemantic(CellIndex(1, 0, 0), 3.0f);
  grid.setGeometry(CellIndex(2, 0, 0), 64, 0, 0, 1.0f);
  grid.takeChanged();
  grid.clearSemantic();
  EXPECT_EQ(grid.find(CellIndex(1, 0, 0)), nullptr);
  ASSERT_NE(grid.find(CellIndex(0, 0, 0)), nullptr);
  EXPECT_EQ(grid.find(CellIndex(0, 0, 0))->semantic_info_nats, 0.0f);
  EXPECT_EQ(grid.find(CellIndex(0, 0, 0))->geometry_info_nats, 1.0f);
  const std::vector<CellIndex> expected = {CellIndex(0, 0, 0), CellIndex(1, 0, 0)};
  EXPECT_EQ(grid.takeChanged(), expected);  // cell 2 had no semantics: untouched
}

TEST(InfoGrid, CellIndexingFloorsNegativeCoordinates) {
  InfoGrid grid(4, 0.05);
  EXPECT_EQ(grid.cellOfVoxel(VoxelIndex(0, 3, 4)), CellIndex(0, 0, 1));
  EXPECT_EQ(grid.cellOfVoxel(VoxelIndex(-1, -4, -5)), CellIndex(-1, -1, -2));
  EXPECT_EQ(grid.cellOfPoint(Eigen::Vector3d(-0.01, 0.19, 0.21)), CellIndex(-1, 0, 1));
  InfoGrid coarse(8, 0.05);
  EXPECT_DOUBLE_EQ(coarse.cellSizeM(), 0.4);
  EXPECT_EQ(coarse.cellOfVoxel(VoxelIndex(15, 16, -8)), CellIndex(1, 2, -1));
}

TEST(InfoWeights, ValidateNamesTheField) {
  InfoWeights w;
  EXPECT_TRUE(w.validate().ok());
  w.beta = -1.0;
  EXPECT_NE(w.validate().message().find("beta"), std::string::npos);
  w = InfoWeights();
  w.unknown_voxel_info_nats = std::nan("");
  EXPECT_NE(w.validate().message().find("unknown_voxel_info_nats"), std::string::npos);
}

}  // namespace
}  // namespace asu::planner
