#include "asu_eval/object_eval.h"

#include <gtest/gtest.h>

#include "asu_sim/house_generator.h"

namespace asu::semantic {
namespace {

constexpr double kS = 0.05;
const ClassId kWall = ToId(SemanticClass::kWall);
const ClassId kChair = ToId(SemanticClass::kChair);
const ClassId kSofa = ToId(SemanticClass::kSofa);
const ClassId kTable = ToId(SemanticClass::kTable);
const ClassId kLamp = ToId(SemanticClass::kLamp);

Eigen::AlignedBox3d Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
}

void AddGtBox(sim::GroundTruthGrid* grid, const VoxelIndex& lo, const VoxelIndex& hi,
              ClassId class_id, InstanceId instance_id) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z)
        grid->voxels.push_back({VoxelIndex(x, y, z), class_id, instance_id});
}

ObjectInstance Predicted(ObjectId id, ClassId class_id, const Eigen::AlignedBox3d& box) {
  ObjectInstance o;
  o.id = id;
  o.class_id = class_id;
  o.box_map_m = box;
  return o;
}

GroundTruthObject Truth(InstanceId id, ClassId class_id, const Eigen::AlignedBox3d& box) {
  GroundTruthObject o;
  o.instance_id = id;
  o.class_id = class_id;
  o.box_map_m = box;
  return o;
}

TEST(Box3dIou, KnownBoxes) {
  const Eigen::AlignedBox3d unit = Box(0, 0, 0, 1, 1, 1);
  EXPECT_DOUBLE_EQ(Box3dIou(unit, unit), 1.0);
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Box(0.5, 0, 0, 1.5, 1, 1)), 0.5 / 1.5);
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Box(0.5, 0.5, 0.5, 1.5, 1.5, 1.5)), 0.125 / 1.875);
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Box(0, 0, 0, 2, 2, 2)), 1.0 / 8.0);             // contained
  EXPECT_DOUBLE_EQ(Box3dIou(Box(0, 0, 0, 2, 2, 2), unit), 1.0 / 8.0);             // symmetric
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Box(1, 0, 0, 2, 1, 1)), 0.0);                   // touching faces
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Box(3, 3, 3, 4, 4, 4)), 0.0);                   // disjoint
  EXPECT_DOUBLE_EQ(Box3dIou(unit, Eigen::AlignedBox3d()), 0.0);                   // empty
  EXPECT_DOUBLE_EQ(Box3dIou(Box(0, 0, 0, 1, 1, 0), Box(0, 0, 0, 1, 1, 0)), 0.0);  // flat
}

TEST(ObjectEvalConfig, ValidateNamesTheBadField) {
  EXPECT_TRUE(ObjectEvalConfig().validate().ok());
  ObjectEvalConfig c;
  c.min_gt_voxels = 0;
  EXPECT_NE(c.validate().message().find("min_gt_voxels"), std::string::npos);
  c = ObjectEvalConfig();
  c.object_classes = {kWall, 99};
  EXPECT_NE(c.validate().message().find("object_classes"), std::string::npos);
}

sim::GroundTruthGrid SmallHouse() {
  sim::GroundTruthGrid grid;
  grid.voxel_size_m = kS;
  AddGtBox(&grid, {-10, -10, 0}, {10, -10, 20}, kWall, 1);  // structure: not an object
  AddGtBox(&grid, {0, 0, 0}, {4, 4, 3}, kChair, 2);         // 100 voxels
  AddGtBox(&grid, {0, 0, 4}, {4, 0, 9}, kChair, 2);         // backrest: +30
  AddGtBox(&grid, {8, 0, 0}, {17, 3, 1}, kTable, 3);        // 80 voxels
  AddGtBox(&grid, {-5, 5, 0}, {-3, 7, 3}, kLamp, 4);        // 36 voxels: too small
  AddGtBox(&grid, {20, 20, 0}, {24, 24, 1}, kSofa, 0);      // no instance id: skipped
  return grid;
}

TEST(GroundTruthObjects, GroupsInstancesOfObjectClasses) {
  const std::vector<GroundTruthObject> objects = GroundTruthObjects(SmallHouse());
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].instance_id, 2);
  EXPECT_EQ(objects[0].class_id, kChair);
  EXPECT_EQ(objects[0].num_voxels, 130);
  EXPECT_TRUE(objects[0].box_map_m.min().isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(objects[0].box_map_m.max().isApprox(Eigen::Vector3d(0.25, 0.25, 0.5)));
  EXPECT_EQ(objects[1].instance_id, 3);
  EXPECT_EQ(objects[1].class_id, kTable);
  EXPECT_TRUE(objects[1].box_map_m.min().isApprox(Eigen::Vector3d(0.4, 0, 0)));
  EXPECT_TRUE(objects[1].box_map_m.max().isApprox(Eigen::Vector3d(0.9, 0.2, 0.1)));

  ObjectEvalConfig config;
  config.min_gt_voxels = 30;
  EXPECT_EQ(GroundTruthObjects(SmallHouse(), config).size(), 3u);  // the lamp too
  config.object_classes = {kTable};
  ASSERT_EQ(GroundTruthObjects(SmallHouse(), config).size(), 1u);
}

TEST(MatchObjects, PrecisionRecallAndPerClassCounts) {
  const std::vector<GroundTruthObject> truth = {
      Truth(1, kChair, Box(0, 0, 0, 1, 1, 1)),
      Truth(2, kChair, Box(5, 0, 0, 6, 1, 1)),
      Truth(3, kTable, Box(10, 0, 0, 12, 1, 1)),
  };
  const std::vector<ObjectInstance> predicted = {
      Predicted(10, kChair, Box(0.1, 0, 0, 1, 1, 1)),    // IoU 0.9 with 1: true positive
      Predicted(11, kChair, Box(0, 0, 0, 1.2, 1, 1)),    // IoU 0.83 with 1: duplicate, false
      Predicted(12, kChair, Box(5.8, 0, 0, 6.8, 1, 1)),  // IoU 0.2/1.8 with 2: below threshold
      Predicted(13, kSofa, Box(10, 0, 0, 12, 1, 1)),     // right box, wrong class
  };
  const ObjectMatchResult r = MatchObjects(predicted, truth);
  EXPECT_EQ(r.total.predicted, 4);
  EXPECT_EQ(r.total.ground_truth, 3);
  EXPECT_EQ(r.total.true_positives, 1);
  EXPECT_DOUBLE_EQ(r.precision, 0.25);
  EXPECT_DOUBLE_EQ(r.recall, 1.0 / 3.0);
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].predicted_id, 10u);
  EXPECT_EQ(r.matches[0].ground_truth_id, 1);
  EXPECT_NEAR(r.matches[0].iou, 0.9, 1e-12);
  EXPECT_EQ(r.per_class[kChair].predicted, 3);
  EXPECT_EQ(r.per_class[kChair].ground_truth, 2);
  EXPECT_EQ(r.per_class[kChair].true_positives, 1);
  EXPECT_EQ(r.per_class[kSofa].predicted, 1);
  EXPECT_EQ(r.per_class[kTable].ground_truth, 1);
  EXPECT_EQ(r.per_class[kTable].true_positives, 0);
  EXPECT_DOUBLE_EQ(ObjectPrecision(r.per_class[kChair]), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(ObjectRecall(r.per_class[kChair]), 0.5);

  // A lower threshold admits the 0.11 pair as well.
  EXPECT_EQ(MatchObjects(predicted, truth, 0.1).total.true_positives, 2);
}

TEST(MatchObjects, GreedyByDescendingIou) {
  // Two identical true boxes, two predictions: the better one takes G1, the other G2.
  const std::vector<GroundTruthObject> twins = {Truth(1, kChair, Box(0, 0, 0, 1, 1, 1)),
                                                Truth(2, kChair, Box(0, 0, 0, 1, 1, 1))};
  std::vector<ObjectInstance> predicted = {Predicted(1, kChair, Box(0, 0, 0, 0.55, 1, 1)),
                                           Predicted(2, kChair, Box(0, 0, 0, 0.6, 1, 1))};
  ObjectMatchResult r = MatchObjects(predicted, twins);
  EXPECT_EQ(r.total.true_positives, 2);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].predicted_id, 2u);  // IoU 0.6 first, the tie between G1 and G2 to G1
  EXPECT_EQ(r.matches[0].ground_truth_id, 1);
  EXPECT_EQ(r.matches[1].predicted_id, 1u);
  EXPECT_EQ(r.matches[1].ground_truth_id, 2);

  // P1 has IoU 2/3 with both G1 and G2; P2 has 1/3 with G1 only. Greedy gives G1 to P1 (tie to
  // the smaller gt id), so P2 finds nothing, although P1-G2 + P2-G1 would match both.
  const std::vector<GroundTruthObject> apart = {Truth(1, kChair, Box(0, 0, 0, 1, 1, 1)),
                                                Truth(2, kChair, Box(0.4, 0, 0, 1.4, 1, 1))};
  predicted = {Predicted(1, kChair, Box(0.2, 0, 0, 1.2, 1, 1)),
               Predicted(2, kChair, Box(-0.5, 0, 0, 0.5, 1, 1))};
  r = MatchObjects(predicted, apart);
  EXPECT_EQ(r.total.true_positives, 1);
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].predicted_id, 1u);
  EXPECT_EQ(r.matches[0].ground_truth_id, 1);
  EXPECT_NEAR(r.matches[0].iou, 2.0 / 3.0, 1e-12);
}

TEST(MatchObjects, EmptySidesFollowTheDocumentedRule) {
  const std::vector<GroundTruthObject> truth = {Truth(1, kChair, Box(0, 0, 0, 1, 1, 1))};
  const std::vector<ObjectInstance> predicted = {Predicted(1, kChair, Box(5, 5, 5, 6, 6, 6))};
  ObjectMatchResult r = MatchObjects({}, {});
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  r = MatchObjects({}, truth);
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.0);
  r = MatchObjects(predicted, {});
  EXPECT_DOUBLE_EQ(r.precision, 0.0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
}

TEST(CountIdentifiedObjects, HalfOfTheVoxelsWithTheRightClass) {
  const sim::GroundTruthGrid grid = SmallHouse();
  std::unordered_map<VoxelIndex, ClassId, IndexHash> labels;
  // Chair (130 voxels): exactly 65 labelled chair -> identified. Table (80): 39 -> not.
  int chair = 0, table = 0;
  for (const sim::LabeledVoxel& v : grid.voxels) {
    if (v.instance_id == 2 && chair < 65) {
      labels[v.index] = kChair;
      ++chair;
    } else if (v.instance_id == 3) {
      labels[v.index] = table < 39 ? kTable : kSofa;  // the rest of the table wrong
      table += table < 39 ? 1 : 0;
    }
  }
  ASSERT_EQ(chair, 65);
  ASSERT_EQ(table, 39);
  IdentifiedObjects r = CountIdentifiedObjects(grid, LabelLookupFromMap(labels));
  EXPECT_EQ(r.ground_truth, 2);
  EXPECT_EQ(r.identified, 1);
  EXPECT_EQ(r.identified_ids, (std::vector<InstanceId>{2}));
  EXPECT_EQ(r.ground_truth_per_class[kChair], 1);
  EXPECT_EQ(r.identified_per_class[kChair], 1);
  EXPECT_EQ(r.ground_truth_per_class[kTable], 1);
  EXPECT_EQ(r.identified_per_class[kTable], 0);

  // One more table voxel makes 40 of 80.
  for (const sim::LabeledVoxel& v : grid.voxels)
    if (v.instance_id == 3 && labels.at(v.index) == kSofa) {
      labels[v.index] = kTable;
      break;
    }
  EXPECT_EQ(CountIdentifiedObjects(grid, LabelLookupFromMap(labels)).identified, 2);

  // A function lookup: everything labelled chair identifies only the chair; nothing, nothing.
  r = CountIdentifiedObjects(grid, [](const VoxelIndex&, ClassId* c) {
    *c = kChair;
    return true;
  });
  EXPECT_EQ(r.identified_ids, (std::vector<InstanceId>{2}));
  r = CountIdentifiedObjects(grid, [](const VoxelIndex&, ClassId*) { return false; });
  EXPECT_EQ(r.identified, 0);
  EXPECT_EQ(r.ground_truth, 2);
}

TEST(ObjectEval, TrackerOnPerfectLabelsFindsEveryObject) {
  const sim::GroundTruthGrid grid = SmallHouse();
  std::vector<LabeledVoxel> labels;
  for (const sim::LabeledVoxel& v : grid.voxels) labels.push_back({v.index, v.class_id, 1.0f});
  ObjectTracker tracker{ObjectTrackerConfig()};
  ObjectUpdate update;
  ASSERT_TRUE(tracker.update(labels, grid.voxel_size_m, &update).ok());
  const std::vector<GroundTruthObject> truth = GroundTruthObjects(grid);
  // The sofa without an instance id is an object to the tracker but not in the ground truth.
  EXPECT_EQ(update.instances.size(), 3u);
  const ObjectMatchResult r = MatchObjects(update.instances, truth);
  EXPECT_EQ(r.total.true_positives, 2);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);
  EXPECT_DOUBLE_EQ(r.precision, 2.0 / 3.0);
  for (const ObjectMatch& m : r.matches) EXPECT_DOUBLE_EQ(m.iou, 1.0);
}

TEST(ObjectEval, TrackerOnAGeneratedHouseWithPerfectLabelsRecoversEveryObject) {
  sim::Scene scene;
  ASSERT_TRUE(sim::GenerateHouse(sim::HouseConfig(), 3, &scene).ok());
  const sim::GroundTruthGrid grid = sim::ComputeGroundTruth(scene);
  std::vector<LabeledVoxel> labels;
  std::unordered_map<VoxelIndex, ClassId, IndexHash> label_map;
  for (const sim::LabeledVoxel& v : grid.voxels) {
    labels.push_back({v.index, v.class_id, 1.0f});
    label_map[v.index] = v.class_id;
  }
  ObjectTracker tracker{ObjectTrackerConfig()};
  ObjectUpdate update;
  ASSERT_TRUE(tracker.update(labels, grid.voxel_size_m, &update).ok());
  const std::vector<GroundTruthObject> truth = GroundTruthObjects(grid);
  EXPECT_GT(truth.size(), 10u);
  EXPECT_EQ(update.instances.size(), truth.size());
  const ObjectMatchResult r = MatchObjects(update.instances, truth);
  EXPECT_EQ(r.total.true_positives, static_cast<int>(truth.size()));
  for (const ObjectMatch& m : r.matches) EXPECT_DOUBLE_EQ(m.iou, 1.0);
  const IdentifiedObjects identified = CountIdentifiedObjects(grid, LabelLookupFromMap(label_map));
  EXPECT_EQ(identified.identified, static_cast<int>(truth.size()));
}

}  // namespace
}  // namespace asu::semantic
