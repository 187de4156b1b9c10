// The object side of the semantic node: tracker input from the map, objects and markers out.
#include "asu_semantic/ros/object_msg_conversions.h"

#include <gtest/gtest.h>

namespace asu::semantic {
namespace {

constexpr ClassId kChair = 6;

// A block holding `count` voxels (linear indices 0..count-1) of class `label` at probability p.
SemanticBlock SlabBlock(const BlockIndex& index, int count, ClassId label, float p) {
  SemanticBlock b;
  b.index = index;
  for (int v = 0; v < count; ++v) {
    b.voxels.push_back(static_cast<std::uint16_t>(v));
    b.label.push_back(label);
    for (int k = 0; k < kNumClasses; ++k) b.prob.push_back(k == label ? p : (1.0f - p) / 16);
  }
  b.prev_prob.assign(b.prob.size(), 0.0f);
  b.has_prev.assign(b.voxels.size(), 0);
  return b;
}

TEST(ObjectMsgConversions, LabeledVoxelsHaveGlobalIndicesAndClampedConfidence) {
  SemanticBlockStore store;
  store[BlockIndex(-1, 0, 0)] = SlabBlock(BlockIndex(-1, 0, 0), 2, kChair, 0.7f);
  store[BlockIndex(0, 0, 0)] = SlabBlock(BlockIndex(0, 0, 0), 1, 2, 1.0000001f);
  const std::vector<LabeledVoxel> voxels = LabeledVoxelsOf(store);
  ASSERT_EQ(voxels.size(), 3u);
  EXPECT_EQ(voxels[0].index, VoxelIndex(-8, 0, 0));
  EXPECT_EQ(voxels[1].index, VoxelIndex(-7, 0, 0));
  EXPECT_EQ(voxels[0].class_id, kChair);
  EXPECT_FLOAT_EQ(voxels[0].confidence, 0.7f);
  EXPECT_EQ(voxels[2].index, VoxelIndex(0, 0, 0));
  EXPECT_LE(voxels[2].confidence, 1.0f);
}

TEST(ObjectMsgConversions, ObjectsAndMarkersFollowTheTracker) {
  // A chair slab of 64 voxels (one full z-layer of 8 x 8 in block (0, 0, 0)) and a floor slab.
  SemanticBlockStore store;
  store[BlockIndex(0, 0, 0)] = SlabBlock(BlockIndex(0, 0, 0), 64, kChair, 0.75f);
  store[BlockIndex(2, 0, 0)] = SlabBlock(BlockIndex(2, 0, 0), 64, 2, 0.9f);
  ObjectTrackerConfig config;
  config.min_voxels = 40;
  ObjectTracker tracker(config);
  ObjectUpdate update;
  ASSERT_TRUE(tracker.update(LabeledVoxelsOf(store), 0.05, &update).ok());
  ASSERT_EQ(update.instances.size(), 1u);  // floor is not an object class

  std_msgs::Header header;
  header.frame_id = "map";
  asu_msgs::SemanticObjects objects;
  ToSemanticObjectsMsg(update, {}, header, &objects);
  EXPECT_EQ(objects.header.frame_id, "map");
  ASSERT_EQ(objects.objects.size(), 1u);
  const asu_msgs::SemanticObject& o = objects.objects[0];
  EXPECT_EQ(o.id, update.instances[0].id);
  EXPECT_EQ(o.class_id, kChair);
  EXPECT_EQ(o.class_name, "chair");
  EXPECT_EQ(o.num_voxels, 64u);
  EXPECT_NEAR(o.confidence, 0.75f, 1e-6);
  EXPECT_NEAR(o.box_min_m.x, 0.0, 1e-9);
  EXPECT_NEAR(o.box_max_m.x, 0.4, 1e-9);
  EXPECT_NEAR(o.box_max_m.z, 0.05, 1e-9);
  EXPECT_NEAR(o.centroid_m.y, 0.2, 1e-9);
  EXPECT_NEAR(o.centroid_m.z, 0.025, 1e-9);
  EXPECT_TRUE(objects.removed_ids.empty());

  visualization_msgs::MarkerArray markers;
  ToObjectMarkers(update, {}, header, &markers);
  ASSERT_EQ(markers.markers.size(), 2u);
  const visualization_msgs::Marker& box = markers.markers[0];
  EXPECT_EQ(box.ns, kObjectBoxNamespace);
  EXPECT_EQ(box.id, static_cast<int>(o.id));
  EXPECT_EQ(box.type, visualization_msgs::Marker::CUBE);
  EXPECT_EQ(box.action, visualization_msgs::Marker::ADD);
  EXPECT_NEAR(box.pose.position.x, 0.2, 1e-9);
  EXPECT_NEAR(box.scale.x, 0.4, 1e-9);
  EXPECT_NEAR(box.scale.z, 0.05, 1e-9);
  EXPECT_FLOAT_EQ(box.color.r, ClassInfoOf(kChair).rgb[0] / 255.0f);
  EXPECT_EQ(box.header.frame_id, "map");
  const visualization_msgs::Marker& text = markers.markers[1];
  EXPECT_EQ(text.ns, kObjectLabelNamespace);
  EXPECT_EQ(text.id, static_cast<int>(o.id));
  EXPECT_EQ(text.type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(text.text, "chair 0.75");
  EXPECT_GT(text.pose.position.z, o.box_max_m.z);

  // The chair disappears: its id is removed, and so is an id dropped by a tracker reset.
  store.erase(BlockIndex(0, 0, 0));
  ASSERT_TRUE(tracker.update(LabeledVoxelsOf(store), 0.05, &update).ok());
  EXPECT_TRUE(update.instances.empty());
  ToSemanticObjectsMsg(update, {99}, header, &objects);
  EXPECT_TRUE(objects.objects.empty());
  EXPECT_EQ(objects.removed_ids, (std::vector<std::uint32_t>{o.id, 99}));
  ToObjectMarkers(update, {99}, header, &markers);
  ASSERT_EQ(markers.markers.size(), 4u);
  for (const auto& m : markers.markers) EXPECT_EQ(m.action, visualization_msgs::Marker::DELETE);
  EXPECT_EQ(markers.markers[0].id, static_cast<int>(o.id));
  EXPECT_EQ(markers.markers[0].ns, kObjectBoxNamespace);
  EXPECT_EQ(markers.markers[1].ns, kObjectLabelNamespace);
  EXPECT_EQ(markers.markers[3].id, 99);
}

}  // namespace
}  // namespace asu::semantic
