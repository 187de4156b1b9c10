#include "asu_semantic/object_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

namespace asu::semantic {
namespace {

constexpr double kS = 0.05;
const ClassId kWall = ToId(SemanticClass::kWall);
const ClassId kFloor = ToId(SemanticClass::kFloor);
const ClassId kChair = ToId(SemanticClass::kChair);
const ClassId kSofa = ToId(SemanticClass::kSofa);
const ClassId kTable = ToId(SemanticClass::kTable);

// Appends the voxels of the inclusive index box [lo, hi].
void AddBox(std::vector<LabeledVoxel>* voxels, const VoxelIndex& lo, const VoxelIndex& hi,
            ClassId class_id, float confidence = 0.9f) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z)
        voxels->push_back({VoxelIndex(x, y, z), class_id, confidence});
}

// A 3-D checkerboard of the box [lo, hi]: voxels with x + y + z of the given parity. It is
// 26-connected, and shifting it by one voxel along an axis shares no voxel with the original.
void AddCheckerboard(std::vector<LabeledVoxel>* voxels, const VoxelIndex& lo, const VoxelIndex& hi,
                     ClassId class_id, int parity) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z)
        if (((x + y + z) % 2 + 2) % 2 == parity)
          voxels->push_back({VoxelIndex(x, y, z), class_id, 0.8f});
}

ObjectUpdate Update(ObjectTracker* tracker, const std::vector<LabeledVoxel>& voxels) {
  ObjectUpdate result;
  const Status status = tracker->update(voxels, kS, &result);
  EXPECT_TRUE(status.ok()) << status.message();
  return result;
}

std::vector<ObjectId> Ids(const ObjectUpdate& u) {
  std::vector<ObjectId> ids;
  for (const ObjectInstance& o : u.instances) ids.push_back(o.id);
  return ids;
}

const ObjectInstance* Find(const ObjectUpdate& u, ObjectId id) {
  for (const ObjectInstance& o : u.instances)
    if (o.id == id) return &o;
  return nullptr;
}

using IdList = std::vector<ObjectId>;

TEST(ObjectTrackerConfig, ValidateNamesTheBadField) {
  EXPECT_TRUE(ObjectTrackerConfig().validate().ok());
  ObjectTrackerConfig c;
  c.min_voxels = 0;
  EXPECT_NE(c.validate().message().find("min_voxels"), std::string::npos);
  c = ObjectTrackerConfig();
  c.connectivity = 8;
  EXPECT_NE(c.validate().message().find("connectivity"), std::string::npos);
  c = ObjectTrackerConfig();
  c.object_classes = {kChair, kChair};
  EXPECT_NE(c.validate().message().find("object_classes"), std::string::npos);
  c.object_classes = {0};
  EXPECT_FALSE(c.validate().ok());
  c.object_classes = {kNumClasses};
  EXPECT_FALSE(c.validate().ok());
  c.object_classes = {};
  EXPECT_FALSE(c.validate().ok());
  c = ObjectTrackerConfig();
  c.fallback_box_iou = 0.0;
  EXPECT_NE(c.validate().message().find("fallback_box_iou"), std::string::npos);
}

TEST(ObjectTracker, DefaultObjectClassesAreDoorAndFurniture) {
  const std::vector<ClassId> classes = DefaultObjectClasses();
  ASSERT_EQ(classes.size(), 13u);
  EXPECT_EQ(classes.front(), ToId(SemanticClass::kDoor));
  EXPECT_EQ(classes.back(), ToId(SemanticClass::kOtherFurniture));
}

TEST(ObjectTracker, ComponentsBoxesCentroidsAndConfidence) {
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {3, 4, 4}, kChair, 0.5f);      // 4*5*5 = 100 voxels
  AddBox(&v, {0, 0, 5}, {3, 4, 5}, kChair, 1.0f);      // 20 more on top: 120 voxels
  AddBox(&v, {10, -6, 0}, {14, -2, 3}, kTable, 0.7f);  // 100 voxels, negative indices
  AddBox(&v, {-20, -20, -1}, {20, 20, -1}, kFloor);    // not an object class
  AddBox(&v, {-20, -21, 0}, {20, -21, 10}, kWall);
  ObjectTracker tracker{ObjectTrackerConfig()};
  const ObjectUpdate u = Update(&tracker, v);
  EXPECT_EQ(u.update_number, 1u);
  EXPECT_EQ(u.num_object_voxels, 220);
  EXPECT_EQ(u.num_components, 2);
  ASSERT_EQ(Ids(u), (IdList{1, 2}));
  EXPECT_EQ(u.added_ids, (IdList{1, 2}));
  EXPECT_TRUE(u.removed_ids.empty());
  EXPECT_TRUE(u.changed_ids.empty());

  const ObjectInstance& chair = u.instances[0];  // smaller voxel index: the first new id
  EXPECT_EQ(chair.class_id, kChair);
  EXPECT_EQ(chair.num_voxels, 120);
  EXPECT_TRUE(chair.box_map_m.min().isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(chair.box_map_m.max().isApprox(Eigen::Vector3d(0.2, 0.25, 0.3)));
  // Centroid of voxel centres: x, y symmetric; z = (100 * 2 + 20 * 5) / 120 = 2.5 -> 3.0 * s.
  EXPECT_TRUE(chair.centroid_map_m.isApprox(Eigen::Vector3d(0.1, 0.125, 3.0 * kS)));
  EXPECT_NEAR(chair.confidence, (100 * 0.5 + 20 * 1.0) / 120.0, 1e-6);
  EXPECT_EQ(chair.first_seen_update, 1u);
  EXPECT_EQ(chair.last_changed_update, 1u);

  const ObjectInstance& table = u.instances[1];
  EXPECT_EQ(table.class_id, kTable);
  EXPECT_EQ(table.num_voxels, 100);
  EXPECT_TRUE(table.box_map_m.min().isApprox(Eigen::Vector3d(0.5, -0.3, 0.0)));
  EXPECT_TRUE(table.box_map_m.max().isApprox(Eigen::Vector3d(0.75, -0.05, 0.2)));
  EXPECT_NEAR(table.confidence, 0.7, 1e-6);

  EXPECT_EQ(tracker.instanceAt({1, 1, 1}), 1u);
  EXPECT_EQ(tracker.instanceAt({12, -4, 2}), 2u);
  EXPECT_EQ(tracker.instanceAt({0, 0, -1}), 0u);  // floor
  EXPECT_EQ(tracker.instanceAt({50, 50, 50}), 0u);
}

TEST(ObjectTracker, AdjacentVoxelsOfDifferentClassesStayApart) {
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {4, 4, 4}, kChair);
  AddBox(&v, {5, 0, 0}, {9, 4, 4}, kSofa);
  ObjectTracker tracker{ObjectTrackerConfig()};
  const ObjectUpdate u = Update(&tracker, v);
  ASSERT_EQ(u.instances.size(), 2u);
  EXPECT_EQ(u.instances[0].class_id, kChair);
  EXPECT_EQ(u.instances[1].class_id, kSofa);
}

TEST(ObjectTracker, ConnectivityDecidesCornerAndEdgeContacts) {
  std::vector<LabeledVoxel> corner, edge;
  AddBox(&corner, {0, 0, 0}, {3, 3, 3}, kChair);  // 64 voxels each
  AddBox(&corner, {4, 4, 4}, {7, 7, 7}, kChair);  // touches at one corner
  AddBox(&edge, {0, 0, 0}, {3, 3, 3}, kChair);
  AddBox(&edge, {4, 4, 0}, {7, 7, 3}, kChair);  // touches along an edge
  const std::vector<std::tuple<int, std::size_t, std::size_t>> cases = {
      {26, 1, 1}, {18, 2, 1}, {6, 2, 2}};
  for (const auto& [connectivity, corner_count, edge_count] : cases) {
    ObjectTrackerConfig config;
    config.connectivity = connectivity;
    ObjectTracker a(config), b(config);
    EXPECT_EQ(Update(&a, corner).instances.size(), corner_count) << connectivity;
    EXPECT_EQ(Update(&b, edge).instances.size(), edge_count) << connectivity;
  }
}

TEST(ObjectTracker, ComponentsBelowMinVoxelsAreDropped) {
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {3, 9, 0}, kChair);     // 40 voxels: kept
  AddBox(&v, {10, 0, 0}, {12, 12, 0}, kChair);  // 39 voxels: dropped
  ObjectTracker tracker{ObjectTrackerConfig()};
  const ObjectUpdate u = Update(&tracker, v);
  ASSERT_EQ(u.instances.size(), 1u);
  EXPECT_EQ(u.instances[0].num_voxels, 40);
  EXPECT_EQ(u.num_components, 2);
  EXPECT_EQ(u.num_dropped_components, 1);
  EXPECT_EQ(tracker.instanceAt({11, 0, 0}), 0u);
}

TEST(ObjectTracker, ComponentsBelowMinConfidenceAreDropped) {
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {4, 4, 4}, kChair, 0.9f);     // 125 voxels, confident: kept
  AddBox(&v, {10, 0, 0}, {14, 4, 4}, kChair, 0.55f);  // 125 voxels, mean 0.55: dropped
  AddBox(&v, {20, 0, 0}, {24, 4, 3}, kTable, 0.55f);  // mean 0.64 with the layer above
  AddBox(&v, {20, 0, 4}, {24, 4, 4}, kTable, 1.0f);
  ObjectTrackerConfig config;
  config.min_confidence = 0.6f;
  ObjectTracker tracker{config};
  const ObjectUpdate u = Update(&tracker, v);
  ASSERT_EQ(u.instances.size(), 2u);
  EXPECT_EQ(u.instances[0].class_id, kChair);
  EXPECT_EQ(u.instances[1].class_id, kTable);
  EXPECT_EQ(u.num_dropped_components, 1);
  EXPECT_EQ(tracker.instanceAt({12, 2, 2}), 0u);
  config.min_confidence = 1.5f;
  EXPECT_NE(config.validate().message().find("min_confidence"), std::string::npos);
}

TEST(ObjectTracker, IdStaysWhileAnObjectGrows) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {4, 4, 1}, kSofa);  // 50 voxels
  ObjectUpdate u = Update(&tracker, v);
  ASSERT_EQ(Ids(u), (IdList{1}));
  for (int layer = 2; layer < 8; ++layer) {
    AddBox(&v, {0, 0, layer}, {4, 4, layer}, kSofa);
    AddBox(&v, {30 + 10 * layer, 0, 0}, {30 + 10 * layer, 0, 0}, kSofa);  // noise, dropped
    u = Update(&tracker, v);
    ASSERT_EQ(Ids(u), (IdList{1})) << "layer " << layer;
    EXPECT_EQ(u.instances[0].num_voxels, 25 * (layer + 1));
    EXPECT_EQ(u.changed_ids, (IdList{1}));
    EXPECT_TRUE(u.added_ids.empty());
    EXPECT_TRUE(u.removed_ids.empty());
    EXPECT_EQ(u.instances[0].first_seen_update, 1u);
    EXPECT_EQ(u.instances[0].last_changed_update, u.update_number);
  }
  // The same voxels again: nothing changed, and the change counter stays.
  const std::uint64_t last = u.update_number;
  u = Update(&tracker, v);
  EXPECT_TRUE(u.changed_ids.empty());
  EXPECT_EQ(u.instances[0].last_changed_update, last);
  // Only the confidence changes: reported as changed.
  for (LabeledVoxel& lv : v) lv.confidence = 0.4f;
  u = Update(&tracker, v);
  EXPECT_EQ(u.changed_ids, (IdList{1}));
  EXPECT_NEAR(u.instances[0].confidence, 0.4, 1e-6);
}

TEST(ObjectTracker, SplitKeepsTheIdOnTheLargestOverlap) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> bar;
  AddBox(&bar, {0, 0, 0}, {29, 2, 2}, kTable);  // 270 voxels
  ASSERT_EQ(Ids(Update(&tracker, bar)), (IdList{1}));
  // Cut at x = 8..9: the part of x < 8 (72 voxels) is smaller than the part of x >= 10 (180).
  std::vector<LabeledVoxel> split;
  for (const LabeledVoxel& v : bar)
    if (v.index.x() < 8 || v.index.x() >= 10) split.push_back(v);
  const ObjectUpdate u = Update(&tracker, split);
  ASSERT_EQ(Ids(u), (IdList{1, 2}));
  EXPECT_EQ(Find(u, 1)->num_voxels, 180);
  EXPECT_EQ(Find(u, 2)->num_voxels, 72);
  EXPECT_EQ(u.added_ids, (IdList{2}));
  EXPECT_EQ(u.changed_ids, (IdList{1}));
  EXPECT_TRUE(u.removed_ids.empty());
  EXPECT_EQ(tracker.instanceAt({0, 0, 0}), 2u);
  EXPECT_EQ(tracker.instanceAt({29, 0, 0}), 1u);
}

TEST(ObjectTracker, MergeKeepsTheOldestId) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> small_first, big_later;
  AddBox(&small_first, {0, 0, 0}, {3, 3, 3}, kChair);  // 64 voxels, id 1
  AddBox(&big_later, {10, 0, 0}, {19, 3, 3}, kChair);  // 160 voxels
  ASSERT_EQ(Ids(Update(&tracker, small_first)), (IdList{1}));
  std::vector<LabeledVoxel> both = small_first;
  both.insert(both.end(), big_later.begin(), big_later.end());
  ASSERT_EQ(Ids(Update(&tracker, both)), (IdList{1, 2}));
  // A bridge joins them: the merged object keeps id 1 although it overlaps 2 more.
  AddBox(&both, {4, 0, 0}, {9, 0, 0}, kChair);
  const ObjectUpdate u = Update(&tracker, both);
  ASSERT_EQ(Ids(u), (IdList{1}));
  EXPECT_EQ(u.instances[0].num_voxels, 64 + 160 + 6);
  EXPECT_EQ(u.removed_ids, (IdList{2}));
  EXPECT_EQ(u.changed_ids, (IdList{1}));
  EXPECT_TRUE(u.added_ids.empty());
  EXPECT_EQ(u.instances[0].first_seen_update, 1u);
}

TEST(ObjectTracker, SplitPartOverlappingAnotherInstanceTakesThatId) {
  // Id 1 splits into a large and a small part; the small part also overlaps id 2 and keeps 2.
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> first;
  AddBox(&first, {0, 0, 0}, {19, 1, 1}, kChair);   // id 1: x 0..19, 80 voxels
  AddBox(&first, {30, 0, 0}, {39, 1, 1}, kChair);  // id 2: x 30..39, 40 voxels
  ASSERT_EQ(Ids(Update(&tracker, first)), (IdList{1, 2}));
  std::vector<LabeledVoxel> second;
  AddBox(&second, {0, 0, 0}, {14, 1, 1}, kChair);   // 60 voxels of id 1
  AddBox(&second, {17, 0, 0}, {39, 1, 1}, kChair);  // 3 columns of id 1, all of id 2, gap filled
  const ObjectUpdate u = Update(&tracker, second);
  ASSERT_EQ(Ids(u), (IdList{1, 2}));
  EXPECT_EQ(Find(u, 1)->num_voxels, 60);
  EXPECT_EQ(Find(u, 2)->num_voxels, 23 * 4);
  EXPECT_TRUE(u.added_ids.empty());
  EXPECT_TRUE(u.removed_ids.empty());
}

TEST(ObjectTracker, ClassChangeGivesANewIdAndNeverReusesIds) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {4, 4, 4}, kChair);
  ASSERT_EQ(Ids(Update(&tracker, v)), (IdList{1}));
  for (LabeledVoxel& lv : v) lv.class_id = kSofa;
  ObjectUpdate u = Update(&tracker, v);
  ASSERT_EQ(Ids(u), (IdList{2}));
  EXPECT_EQ(u.instances[0].class_id, kSofa);
  EXPECT_EQ(u.added_ids, (IdList{2}));
  EXPECT_EQ(u.removed_ids, (IdList{1}));
  // Back to chair: neither 1 nor 2 comes back.
  for (LabeledVoxel& lv : v) lv.class_id = kChair;
  u = Update(&tracker, v);
  EXPECT_EQ(Ids(u), (IdList{3}));
  EXPECT_EQ(u.removed_ids, (IdList{2}));
  // Everything gone: removed, and after a reset ids still count up.
  u = Update(&tracker, {});
  EXPECT_TRUE(u.instances.empty());
  EXPECT_EQ(u.removed_ids, (IdList{3}));
  tracker.reset();
  EXPECT_EQ(tracker.updateCount(), 0u);
  EXPECT_EQ(Ids(Update(&tracker, v)), (IdList{4}));
}

TEST(ObjectTracker, ShiftedVoxelsMatchByBoxIou) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> a, shifted, far;
  AddCheckerboard(&a, {0, 0, 0}, {9, 9, 9}, kChair, 0);
  AddCheckerboard(&shifted, {1, 0, 0}, {10, 9, 9}, kChair, 1);  // disjoint; box IoU 9/11
  ASSERT_EQ(Ids(Update(&tracker, a)), (IdList{1}));
  ObjectUpdate u = Update(&tracker, shifted);
  ASSERT_EQ(Ids(u), (IdList{1}));
  EXPECT_EQ(u.changed_ids, (IdList{1}));
  EXPECT_TRUE(u.removed_ids.empty());
  // Shifted by 7 more (odd: still disjoint), box IoU 3/17 < 0.3: a new object.
  AddCheckerboard(&far, {8, 0, 0}, {17, 9, 9}, kChair, 0);
  u = Update(&tracker, far);
  EXPECT_EQ(Ids(u), (IdList{2}));
  EXPECT_EQ(u.removed_ids, (IdList{1}));
  // The fallback needs the same class.
  std::vector<LabeledVoxel> sofa;
  AddCheckerboard(&sofa, {9, 0, 0}, {18, 9, 9}, kSofa, 0);
  u = Update(&tracker, sofa);
  EXPECT_EQ(Ids(u), (IdList{3}));
}

std::vector<LabeledVoxel> RandomScene(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(-60, 60), size(1, 8), cls(1, kNumClasses - 1);
  std::uniform_real_distribution<float> conf(0.0f, 1.0f);
  std::vector<LabeledVoxel> v;
  std::vector<bool> taken(121 * 121 * 121, false);
  for (int b = 0; b < 120; ++b) {
    const VoxelIndex lo(pos(rng), pos(rng), pos(rng) / 3);
    const VoxelIndex hi = lo + VoxelIndex(size(rng), size(rng), size(rng));
    const ClassId c = static_cast<ClassId>(cls(rng));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          if (std::max({std::abs(x), std::abs(y), std::abs(z)}) > 60) continue;
          const int key = (x + 60) * 121 * 121 + (y + 60) * 121 + (z + 60);
          if (taken[key]) continue;
          taken[key] = true;
          v.push_back({VoxelIndex(x, y, z), c, conf(rng)});
        }
  }
  return v;
}

void ExpectSameUpdate(const ObjectUpdate& a, const ObjectUpdate& b) {
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    const ObjectInstance& x = a.instances[i];
    const ObjectInstance& y = b.instances[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.class_id, y.class_id);
    EXPECT_EQ(x.num_voxels, y.num_voxels);
    EXPECT_EQ(x.box_map_m.min(), y.box_map_m.min());
    EXPECT_EQ(x.box_map_m.max(), y.box_map_m.max());
    EXPECT_EQ(x.centroid_map_m, y.centroid_map_m);
    EXPECT_EQ(x.confidence, y.confidence);  // bit-identical
    EXPECT_EQ(x.last_changed_update, y.last_changed_update);
  }
  EXPECT_EQ(a.added_ids, b.added_ids);
  EXPECT_EQ(a.removed_ids, b.removed_ids);
  EXPECT_EQ(a.changed_ids, b.changed_ids);
}

TEST(ObjectTracker, ResultDoesNotDependOnInputOrder) {
  ObjectTrackerConfig config;
  config.min_voxels = 10;
  ObjectTracker sorted_tracker(config), shuffled_tracker(config);
  std::mt19937 rng(7);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    std::vector<LabeledVoxel> v = RandomScene(seed);
    std::vector<LabeledVoxel> shuffled = v;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    const ObjectUpdate a = Update(&sorted_tracker, v);
    const ObjectUpdate b = Update(&shuffled_tracker, shuffled);
    EXPECT_GT(a.instances.size(), 20u);
    ExpectSameUpdate(a, b);
  }
}

TEST(ObjectTracker, BadInputIsAnErrorAndKeepsTheState) {
  ObjectTracker tracker{ObjectTrackerConfig()};
  std::vector<LabeledVoxel> v;
  AddBox(&v, {0, 0, 0}, {4, 4, 4}, kChair);
  Update(&tracker, v);
  ObjectUpdate result;
  auto expect_error = [&](const std::vector<LabeledVoxel>& input, double s, const char* word) {
    const Status status = tracker.update(input, s, &result);
    EXPECT_FALSE(status.ok()) << word;
    EXPECT_NE(status.message().find(word), std::string::npos) << status.message();
    EXPECT_EQ(tracker.updateCount(), 1u);
    EXPECT_EQ(tracker.instances().size(), 1u);
    EXPECT_EQ(tracker.instanceAt({0, 0, 0}), 1u);
  };
  expect_error(v, 0.0, "voxel_size_m");
  expect_error(v, NAN, "voxel_size_m");
  expect_error(v, 0.1, "differs");
  std::vector<LabeledVoxel> twice = v;
  twice.push_back(v[3]);
  expect_error(twice, kS, "twice");
  std::vector<LabeledVoxel> bad_class = v;
  bad_class[0].class_id = kNumClasses;
  expect_error(bad_class, kS, "class id");
  std::vector<LabeledVoxel> bad_conf = v;
  bad_conf[0].confidence = NAN;
  expect_error(bad_conf, kS, "confidence");
  bad_conf[0].confidence = 1.5f;
  expect_error(bad_conf, kS, "confidence");
  std::vector<LabeledVoxel> far = v;
  far[0].index = VoxelIndex(1 << 20, 0, 0);
  expect_error(far, kS, "beyond");
}

}  // namespace
}  // namespace asu::semantic
