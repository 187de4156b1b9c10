#include "asu_sim/coverage_eval.h"

#include <gtest/gtest.h>

#include <map>

namespace asu::sim {
namespace {

const ClassId kWallId = ToId(SemanticClass::kWall);
const ClassId kChairId = ToId(SemanticClass::kChair);
const ClassId kTableId = ToId(SemanticClass::kTable);
const ClassId kSofaId = ToId(SemanticClass::kSofa);

GroundTruthGrid Grid(const std::vector<LabeledVoxel>& voxels) {
  GroundTruthGrid g;
  g.voxel_size_m = 0.05;
  g.voxels = voxels;
  return g;
}

// Sets the labels of whole blocks from global voxel indices (each touched block is replaced).
void SetLabels(CoverageEvaluator* e, const std::vector<std::pair<VoxelIndex, ClassId>>& labels) {
  std::map<std::array<int, 3>, CoverageEvaluator::BlockLabels> blocks;
  for (const auto& [v, c] : labels) {
    const BlockIndex b = BlockIndexOf(v, 8);
    const VoxelIndex l = v - 8 * b;
    blocks[{b.x(), b.y(), b.z()}].push_back(
        {static_cast<std::uint16_t>(l.x() + 8 * (l.y() + 8 * l.z())), c});
  }
  for (const auto& [b, l] : blocks) ASSERT_TRUE(e->setBlock(BlockIndex(b[0], b[1], b[2]), l).ok());
}

TEST(CoverageEval, VoxelExactlyMatched) {
  CoverageEvaluator e(Grid({{VoxelIndex(1, 1, 1), kChairId, 1},
                            {VoxelIndex(10, 10, 10), kTableId, 2},
                            {VoxelIndex(20, 20, 20), 0, 0}}),  // class 0 is not a gt voxel
                      CoverageConfig{});
  SetLabels(&e, {{VoxelIndex(1, 1, 1), kChairId}});
  const CoverageScore s = e.score();
  EXPECT_EQ(s.gt_voxels, 2u);
  EXPECT_EQ(s.observed_voxels, 1u);
  EXPECT_EQ(s.correct_voxels, 1u);
  EXPECT_EQ(s.labelled_voxels, 1u);
  EXPECT_DOUBLE_EQ(s.observedFraction(), 0.5);
  EXPECT_DOUBLE_EQ(s.correctFraction(), 0.5);
  EXPECT_DOUBLE_EQ(s.accuracy(), 1.0);
}

TEST(CoverageEval, OffsetByOneVoxelStillObservedAcrossBlocks) {
  // (7,7,7) and (8,8,8) are corner neighbours in different blocks; (-1,0,0) lies in block -1.
  CoverageEvaluator e(Grid({{VoxelIndex(7, 7, 7), kChairId, 1},
                            {VoxelIndex(-1, 0, 0), kWallId, 2},
                            {VoxelIndex(30, 0, 0), kWallId, 2}}),
                      CoverageConfig{});
  SetLabels(&e, {{VoxelIndex(8, 8, 8), kChairId},
                 {VoxelIndex(0, 0, 0), kWallId},
                 {VoxelIndex(32, 0, 0), kWallId}});  // two voxels off: not observed
  const CoverageScore s = e.score();
  EXPECT_EQ(s.gt_voxels, 3u);
  EXPECT_EQ(s.observed_voxels, 2u);
  EXPECT_EQ(s.correct_voxels, 2u);
  EXPECT_EQ(s.labelled_voxels, 3u);
}

TEST(CoverageEval, WrongClassIsObservedButNotCorrect) {
  CoverageEvaluator e(
      Grid({{VoxelIndex(1, 1, 1), kChairId, 1}, {VoxelIndex(5, 1, 1), kChairId, 1}}),
      CoverageConfig{});
  // Label 0 (unlabeled) is a surface voxel too: it observes but is never correct.
  SetLabels(&e, {{VoxelIndex(1, 1, 1), kTableId}, {VoxelIndex(5, 1, 1), 0}});
  const CoverageScore s = e.score();
  EXPECT_EQ(s.observed_voxels, 2u);
  EXPECT_EQ(s.correct_voxels, 0u);
  EXPECT_DOUBLE_EQ(s.accuracy(), 0.0);
}

// Whether the single gt chair voxel at (4,4,4) is labelled correctly by these labels.
bool ChairCorrect(const std::vector<std::pair<VoxelIndex, ClassId>>& labels) {
  CoverageEvaluator e(Grid({{VoxelIndex(4, 4, 4), kChairId, 1}}), CoverageConfig{});
  SetLabels(&e, labels);
  const CoverageScore s = e.score();
  EXPECT_EQ(s.observed_voxels, 1u);
  return s.correct_voxels == 1;
}

TEST(CoverageEval, NearestNeighbourRingOrder) {
  // The voxel itself beats a face neighbour.
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(4, 4, 4), kChairId}, {VoxelIndex(4, 4, 5), kTableId}}));
  EXPECT_FALSE(ChairCorrect({{VoxelIndex(4, 4, 4), kTableId}, {VoxelIndex(4, 4, 5), kChairId}}));
  // Face beats edge beats corner, whatever the scan order.
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(3, 3, 3), kTableId},
                            {VoxelIndex(4, 3, 3), kSofaId},
                            {VoxelIndex(5, 4, 4), kChairId}}));
  EXPECT_FALSE(ChairCorrect({{VoxelIndex(3, 3, 3), kChairId}, {VoxelIndex(5, 5, 4), kSofaId}}));
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(3, 3, 3), kChairId}}));
  // Within a ring, scan order dz, dy, dx from -1: dz = -1 before dz = +1 ...
  EXPECT_FALSE(ChairCorrect({{VoxelIndex(4, 4, 3), kTableId}, {VoxelIndex(4, 4, 5), kChairId}}));
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(4, 4, 3), kChairId}, {VoxelIndex(4, 4, 5), kTableId}}));
  // ... dy = -1 (offset (0,-1,0)) before dx = -1 (offset (-1,0,0)) ...
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(3, 4, 4), kTableId}, {VoxelIndex(4, 3, 4), kChairId}}));
  // ... and among edges (0,-1,-1) comes before (-1,0,-1) and (1,1,0).
  EXPECT_TRUE(ChairCorrect({{VoxelIndex(5, 5, 4), kTableId},
                            {VoxelIndex(3, 4, 3), kSofaId},
                            {VoxelIndex(4, 3, 3), kChairId}}));
  // Among corners (-1,-1,-1) is first.
  EXPECT_FALSE(ChairCorrect({{VoxelIndex(5, 5, 5), kChairId}, {VoxelIndex(3, 3, 3), kTableId}}));
}

// A row of n gt voxels of one instance along x from x0 (each its own gt voxel).
std::vector<LabeledVoxel> Row(int x0, int y, int n, ClassId c, InstanceId id) {
  std::vector<LabeledVoxel> v;
  for (int i = 0; i < n; ++i) v.push_back({VoxelIndex(x0 + i, y, 0), c, id});
  return v;
}

TEST(CoverageEval, ObjectIdentifiedAtExactlyHalf) {
  std::vector<LabeledVoxel> gt = Row(0, 0, 40, kChairId, 5);                  // object
  for (const LabeledVoxel& v : Row(0, 10, 39, kTableId, 6)) gt.push_back(v);  // too small
  for (const LabeledVoxel& v : Row(0, 20, 50, kWallId, 7)) gt.push_back(v);   // structure
  for (const LabeledVoxel& v : Row(0, 30, 50, kSofaId, 0)) gt.push_back(v);   // no instance
  CoverageConfig config;
  config.min_object_voxels = 40;
  CoverageEvaluator e(Grid(gt), config);
  EXPECT_EQ(e.numObjects(), 1u);
  // Every chair voxel labelled, 20 of 40 correctly: exactly half is identified.
  std::vector<std::pair<VoxelIndex, ClassId>> labels;
  for (int x = 0; x < 40; ++x)
    labels.push_back({VoxelIndex(x, 0, 0), x < 20 ? kChairId : kTableId});
  SetLabels(&e, labels);
  CoverageScore s = e.score();
  EXPECT_EQ(s.objects_total, 1u);
  EXPECT_EQ(s.correct_voxels, 20u);
  EXPECT_EQ(s.objects_identified, 1u);
  // 19 of 40 is not.
  labels[19].second = kTableId;
  SetLabels(&e, labels);
  s = e.score();
  EXPECT_EQ(s.correct_voxels, 19u);
  EXPECT_EQ(s.objects_identified, 0u);

  // Without furniture_only_objects the wall counts too.
  config.furniture_only_objects = false;
  EXPECT_EQ(CoverageEvaluator(Grid(gt), config).numObjects(), 2u);
}

TEST(CoverageEval, SetBlockReplacesAndRemoveBlockForgets) {
  CoverageEvaluator e(
      Grid({{VoxelIndex(1, 1, 1), kChairId, 1}, {VoxelIndex(5, 5, 5), kTableId, 2}}),
      CoverageConfig{});
  const BlockIndex b0(0, 0, 0);
  const std::uint16_t at111 = 1 + 8 * (1 + 8 * 1), at555 = 5 + 8 * (5 + 8 * 5);
  ASSERT_TRUE(e.setBlock(b0, {{at111, kChairId}, {at555, kChairId}, {at555, kTableId}}).ok());
  CoverageScore s = e.score();
  EXPECT_EQ(s.labelled_voxels, 2u);  // the repeated index counts once and keeps the last label
  EXPECT_EQ(s.correct_voxels, 2u);
  // A replacement drops the earlier labels of the block.
  ASSERT_TRUE(e.setBlock(b0, {{at555, kChairId}}).ok());
  s = e.score();
  EXPECT_EQ(s.labelled_voxels, 1u);
  EXPECT_EQ(s.observed_voxels, 1u);
  EXPECT_EQ(s.correct_voxels, 0u);
  // A malformed replacement is refused and leaves the block as it was.
  EXPECT_FALSE(e.setBlock(b0, {{512, kChairId}}).ok());
  EXPECT_FALSE(e.setBlock(b0, {{at111, static_cast<ClassId>(kNumClasses)}}).ok());
  EXPECT_EQ(e.score().labelled_voxels, 1u);
  EXPECT_EQ(e.score().observed_voxels, 1u);
  // Another block, then remove the first one.
  ASSERT_TRUE(e.setBlock(BlockIndex(0, 0, 1), {{at111, kChairId}}).ok());  // voxel (1,1,9)
  EXPECT_EQ(e.numLabelBlocks(), 2u);
  e.removeBlock(b0);
  s = e.score();
  EXPECT_EQ(s.labelled_voxels, 1u);
  EXPECT_EQ(s.observed_voxels, 0u);
  e.removeBlock(BlockIndex(3, 3, 3));  // unknown: no-op
  e.clear();
  EXPECT_EQ(e.numLabelBlocks(), 0u);
  EXPECT_EQ(e.score().labelled_voxels, 0u);
  // An empty block is no block.
  ASSERT_TRUE(e.setBlock(b0, {}).ok());
  EXPECT_EQ(e.numLabelBlocks(), 0u);
}

TEST(CoverageEval, EmptyScoresAreZeroAndConfigIsValidated) {
  CoverageEvaluator e(Grid({}), CoverageConfig{});
  const CoverageScore s = e.score();
  EXPECT_EQ(s.gt_voxels, 0u);
  EXPECT_DOUBLE_EQ(s.observedFraction(), 0.0);
  EXPECT_DOUBLE_EQ(s.correctFraction(), 0.0);
  EXPECT_DOUBLE_EQ(s.accuracy(), 0.0);
  CoverageConfig bad;
  bad.min_object_voxels = 0;
  const Status st = bad.validate();
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("min_object_voxels"), std::string::npos);
  EXPECT_TRUE(CoverageConfig{}.validate().ok());
}

}  // namespace
}  // namespace asu::sim
