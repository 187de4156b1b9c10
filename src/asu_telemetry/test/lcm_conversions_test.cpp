// Every telemetry record survives struct -> LCM bytes -> struct unchanged; the decoder picks the
// type by fingerprint and refuses what is not an ASU message or is cut short.
#include <gtest/gtest.h>

#include <cmath>

#include "asu_telemetry/lcm_conversions.h"
#include "asu_telemetry/message_codec.h"
#include "test_records.h"

namespace asu::telemetry {
namespace {

template <typename T>
T RoundTrip(const T& in, std::int64_t utime = 1234567) {
  const std::vector<std::uint8_t> bytes = Encode(in, utime);
  DecodedMessage out;
  const Status s = Decode(bytes.data(), static_cast<int>(bytes.size()), &out);
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(out.utime, utime);
  EXPECT_TRUE(std::holds_alternative<T>(out.record)) << LcmTypeName(out.record);
  return std::get<T>(out.record);
}

TEST(LcmConversions, PoseRoundTripsIncludingUnknownPan) {
  RobotPose p = test::Pose();
  RobotPose q = RoundTrip(p);
  EXPECT_EQ(q.source, PoseSource::kGroundTruth);
  EXPECT_EQ(q.frame_id, "map");
  EXPECT_EQ(q.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(q.x_m, p.x_m);
  EXPECT_DOUBLE_EQ(q.y_m, p.y_m);
  EXPECT_DOUBLE_EQ(q.yaw_rad, p.yaw_rad);
  EXPECT_DOUBLE_EQ(q.pan_rad, p.pan_rad);
  EXPECT_DOUBLE_EQ(q.linear_mps, p.linear_mps);
  EXPECT_DOUBLE_EQ(q.stamp_s, p.stamp_s);
  p.pan_rad = kUnknown;
  EXPECT_TRUE(std::isnan(RoundTrip(p).pan_rad));
}

TEST(LcmConversions, PlannerStatusKeepsStageOrderAndNames) {
  const PlannerStatus p = test::Planner();
  const PlannerStatus q = RoundTrip(p);
  EXPECT_EQ(q.state, "moving");
  EXPECT_EQ(q.reason, p.reason);
  ASSERT_EQ(q.stages.size(), 3u);
  EXPECT_EQ(q.stages[1].name, "vsf");
  EXPECT_DOUBLE_EQ(q.stages[1].ms, 45.5);
  EXPECT_DOUBLE_EQ(q.total_entropy_nats, p.total_entropy_nats);
  EXPECT_DOUBLE_EQ(q.coverage_fraction, p.coverage_fraction);
  EXPECT_EQ(q.nbv_targets, 7);
  EXPECT_EQ(q.nbv_reached, 5);
}

TEST(LcmConversions, RefereeScoreRoundTripsAndUnnestedCountsAreRefused) {
  const RefereeScore r = test::Referee();
  const RefereeScore q = RoundTrip(r);
  EXPECT_DOUBLE_EQ(q.stamp_s, r.stamp_s);
  EXPECT_EQ(q.gt_voxels, 9000);
  EXPECT_EQ(q.observed_voxels, 8307);
  EXPECT_EQ(q.correct_voxels, 7001);
  EXPECT_DOUBLE_EQ(q.observed_fraction, r.observed_fraction);
  EXPECT_DOUBLE_EQ(q.correct_fraction, r.correct_fraction);
  EXPECT_DOUBLE_EQ(q.voxel_accuracy, r.voxel_accuracy);
  EXPECT_EQ(q.labelled_voxels, 12345);
  EXPECT_EQ(q.objects_total, 9);
  EXPECT_EQ(q.objects_identified, 5);
  EXPECT_DOUBLE_EQ(q.distance_m, 12.25);
  EXPECT_DOUBLE_EQ(q.time_s, 301.5);
  EXPECT_EQ(q.collisions, 2);
  EXPECT_STREQ(LcmTypeName(Record(r)), "referee_score_t");

  asu_lcm::referee_score_t msg;
  ToLcm(r, 1, &msg);
  RefereeScore out;
  msg.observed_voxels = 9001;  // more observed than there are
  EXPECT_FALSE(FromLcm(msg, &out).ok());
  ToLcm(r, 1, &msg);
  msg.objects_identified = 10;
  EXPECT_FALSE(FromLcm(msg, &out).ok());
  ToLcm(r, 1, &msg);
  msg.collisions = -1;
  EXPECT_FALSE(FromLcm(msg, &out).ok());
}

TEST(LcmConversions, HealthKeepsEverySortedValue) {
  const NodeHealth h = test::Health();
  const NodeHealth q = RoundTrip(h);
  EXPECT_EQ(q.name, h.name);
  EXPECT_EQ(q.level, HealthLevel::kWarn);
  EXPECT_EQ(q.message, h.message);
  ASSERT_EQ(q.rates_hz.size(), 2u);
  EXPECT_EQ(q.rates_hz[1].name, "integrated");
  EXPECT_DOUBLE_EQ(q.rates_hz[1].value, 29.5);
  ASSERT_EQ(q.latencies_ms.size(), 1u);
  ASSERT_EQ(q.dropped.size(), 1u);
  EXPECT_EQ(q.dropped[0].count, 3);
  ASSERT_EQ(q.rejected.size(), 1u);
  EXPECT_EQ(q.rejected[0].name, "bad_encoding");
  ASSERT_EQ(q.values.size(), 1u);
  EXPECT_EQ(q.values[0].second, "100000");
}

TEST(LcmConversions, MapStatsAndObjectsRoundTrip) {
  const FusionStats f = RoundTrip(test::Fusion());
  EXPECT_EQ(f.frames_integrated, 300);
  EXPECT_EQ(f.num_blocks, 2058);
  EXPECT_EQ(f.last_error, "no transform");
  const OccupancyStats o = RoundTrip(test::Occupancy());
  EXPECT_EQ(o.num_free, 970467);
  EXPECT_DOUBLE_EQ(o.total_entropy_nats, 1234.5);
  const SemanticStats s = RoundTrip(test::Semantic());
  ASSERT_EQ(s.voxels_per_class.size(), 17u);
  EXPECT_EQ(s.voxels_per_class[1], 300);
  EXPECT_EQ(s.surface_voxels, 1000);
  EXPECT_EQ(s.changes_gated, 25);
  EXPECT_EQ(s.changes_gated_total, 700);
  const ObjectList l = RoundTrip(test::Objects());
  ASSERT_EQ(l.objects.size(), 2u);
  EXPECT_EQ(l.objects[1].class_name, "chair");
  EXPECT_DOUBLE_EQ(l.objects[1].box_max_m[2], 0.9);
  EXPECT_FLOAT_EQ(l.objects[0].confidence, 0.75f);
}

TEST(LcmConversions, NbvPathAndCollisionRoundTrip) {
  const NbvTarget n = RoundTrip(test::Nbv());
  EXPECT_DOUBLE_EQ(n.yaw_rad, test::Nbv().yaw_rad);
  const PlanSummary p = RoundTrip(test::Plan());
  EXPECT_EQ(p.total_poses, 50);
  ASSERT_EQ(p.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(p.poses[2].y_m, 2.0);
  EXPECT_DOUBLE_EQ(p.length_m, 4.5);
  const Collision c = RoundTrip(test::CollisionRecord());
  EXPECT_EQ(c.object_name, "chair_2");
  EXPECT_EQ(c.total_collisions, 3);
}

TEST(LcmConversions, GridIsRunLengthEncodedAndExact) {
  const Grid2d g = test::Grid(40, 30);
  asu_lcm::grid_t l;
  ToLcm(g, 0, &l);
  EXPECT_LT(l.num_runs, 200) << "a room-like grid compresses";
  const Grid2d q = RoundTrip(g);
  EXPECT_EQ(q.width, 40);
  EXPECT_EQ(q.height, 30);
  EXPECT_EQ(q.cells, g.cells);
  EXPECT_DOUBLE_EQ(q.origin_x_m, g.origin_x_m);
  const Grid2d empty = RoundTrip(Grid2d());
  EXPECT_TRUE(empty.cells.empty());
}

TEST(LcmConversions, GridWhoseRunsDoNotAddUpIsRefused) {
  asu_lcm::grid_t l;
  ToLcm(test::Grid(10, 10), 0, &l);
  l.run_lengths[0] += 1;
  Grid2d out;
  const Status s = FromLcm(l, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("101 cells"), std::string::npos) << s.message();
  l.run_lengths[0] = -5;
  EXPECT_FALSE(FromLcm(l, &out).ok());
}

TEST(MessageCodec, RefusesForeignShortAndTruncatedMessages) {
  DecodedMessage out;
  const std::uint8_t junk[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  Status s = Decode(junk, sizeof(junk), &out);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("unknown LCM type"), std::string::npos) << s.message();
  EXPECT_FALSE(Decode(junk, 4, &out).ok());
  std::vector<std::uint8_t> bytes = Encode(test::Planner(), 1);
  s = Decode(bytes.data(), static_cast<int>(bytes.size()) - 3, &out);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("planner_status_t"), std::string::npos) << s.message();
}

TEST(MessageCodec, UnknownHealthLevelIsRefused) {
  asu_lcm::health_t l;
  ToLcm(test::Health(), 0, &l);
  l.level = 9;
  NodeHealth h;
  EXPECT_FALSE(FromLcm(l, &h).ok());
}

}  // namespace
}  // namespace asu::telemetry
