// ROS message -> struct -> LCM bytes -> struct -> ROS message gives the message back (the fields
// telemetry carries); malformed messages are refused with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "asu_telemetry/message_codec.h"
#include "asu_telemetry/ros/ros_conversions.h"

namespace asu::telemetry::ros_conv {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Through the wire and back into a struct of the same type.
template <typename T>
T ThroughLcm(const T& in) {
  const std::vector<std::uint8_t> bytes = Encode(in, 42);
  DecodedMessage m;
  EXPECT_TRUE(Decode(bytes.data(), static_cast<int>(bytes.size()), &m).ok());
  return std::get<T>(m.record);
}

geometry_msgs::Quaternion Yaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

TEST(RosConversions, OdometryRoundTrips) {
  nav_msgs::Odometry msg;
  msg.header.stamp = ros::Time(12.5);
  msg.header.frame_id = "odom";
  msg.child_frame_id = "base_link";
  msg.pose.pose.position.x = 1.25;
  msg.pose.pose.position.y = -3.5;
  msg.pose.pose.orientation = Yaw(2.0);
  msg.twist.twist.linear.x = 0.3;
  msg.twist.twist.angular.z = -0.2;
  RobotPose pose;
  ASSERT_TRUE(FromRos(msg, PoseSource::kOdom, 0.4, &pose).ok());
  EXPECT_NEAR(pose.yaw_rad, 2.0, 1e-12);
  nav_msgs::Odometry back;
  ToRos(ThroughLcm(pose), &back);
  EXPECT_EQ(back.header.stamp, msg.header.stamp);
  EXPECT_EQ(back.header.frame_id, "odom");
  EXPECT_EQ(back.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(back.pose.pose.position.x, 1.25);
  EXPECT_DOUBLE_EQ(back.pose.pose.position.y, -3.5);
  EXPECT_NEAR(back.pose.pose.orientation.z, msg.pose.pose.orientation.z, 1e-12);
  EXPECT_NEAR(back.pose.pose.orientation.w, msg.pose.pose.orientation.w, 1e-12);
  EXPECT_DOUBLE_EQ(back.twist.twist.linear.x, 0.3);
  EXPECT_DOUBLE_EQ(back.twist.twist.angular.z, -0.2);
  EXPECT_DOUBLE_EQ(ThroughLcm(pose).pan_rad, 0.4);
}

TEST(RosConversions, NonFinitePosesAndZeroQuaternionsAreRefused) {
  nav_msgs::Odometry msg;
  msg.pose.pose.orientation.w = 1.0;
  msg.pose.pose.position.x = kNaN;
  RobotPose pose;
  pose.x_m = 7.0;
  Status s = FromRos(msg, PoseSource::kOdom, kNaN, &pose);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not finite"), std::string::npos) << s.message();
  EXPECT_DOUBLE_EQ(pose.x_m, 7.0) << "out untouched";
  msg.pose.pose.position.x = 0.0;
  msg.pose.pose.orientation.w = 0.0;
  s = FromRos(msg, PoseSource::kOdom, kNaN, &pose);
  EXPECT_NE(s.message().find("quaternion is zero"), std::string::npos) << s.message();
  msg.pose.pose.orientation.w = 1.0;
  msg.twist.twist.linear.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(FromRos(msg, PoseSource::kOdom, kNaN, &pose).ok());

  geometry_msgs::TransformStamped t;
  t.header.frame_id = "map";
  t.child_frame_id = "base_link";
  t.transform.rotation.w = 1.0;
  t.transform.translation.y = kNaN;
  s = FromRos(t, 0.0, &pose);
  EXPECT_NE(s.message().find("map -> base_link"), std::string::npos) << s.message();
}

TEST(RosConversions, TransformGivesTheTfPose) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(3.0);
  t.header.frame_id = "map";
  t.child_frame_id = "base_link";
  t.transform.translation.x = 2.0;
  t.transform.translation.y = 1.0;
  // A non-unit quaternion of yaw -1: the scale does not change the heading.
  const geometry_msgs::Quaternion q = Yaw(-1.0);
  t.transform.rotation.z = 2.0 * q.z;
  t.transform.rotation.w = 2.0 * q.w;
  RobotPose pose;
  ASSERT_TRUE(FromRos(t, 0.5, &pose).ok());
  EXPECT_EQ(pose.source, PoseSource::kTf);
  EXPECT_NEAR(pose.yaw_rad, -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(pose.pan_rad, 0.5);
  EXPECT_TRUE(std::isnan(pose.linear_mps));
  EXPECT_DOUBLE_EQ(pose.stamp_s, 3.0);
}

TEST(RosConversions, PlannerStatusRoundTripsAndMismatchedStagesAreRefused) {
  asu_msgs::PlannerStatus msg;
  msg.header.stamp = ros::Time(40.0);
  msg.state = "stuck";
  msg.reason = "no safe view with positive score";
  msg.total_entropy_nats = 1234.5;
  msg.coverage_fraction = 0.75;
  msg.stage_names = {"entropy", "vsf", "nbv", "astar"};
  msg.stage_ms = {1.0, 20.5, 0.5, 8.25};
  msg.nbv_targets = 9;
  msg.nbv_reached = 7;
  PlannerStatus status;
  ASSERT_TRUE(FromRos(msg, &status).ok());
  asu_msgs::PlannerStatus back;
  ToRos(ThroughLcm(status), &back);
  EXPECT_EQ(back, msg);
  msg.stage_ms.pop_back();
  const Status s = FromRos(msg, &status);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("4 stage names but 3 stage times"), std::string::npos) << s.message();
}

TEST(RosConversions, DiagnosticStatusFollowsTheKeyConvention) {
  diagnostic_msgs::DiagnosticStatus msg;
  msg.name = "asu_fusion: integration";
  msg.hardware_id = "none";
  msg.level = diagnostic_msgs::DiagnosticStatus::WARN;
  msg.message = "1 frames dropped";
  for (const auto& [k, v] :
       std::vector<std::pair<std::string, std::string>>{{"rate_hz/frames", "30"},
                                                        {"latency_ms/integrate", "2.5"},
                                                        {"dropped/no_transform", "1"},
                                                        {"rejected/bad_encoding", "0"},
                                                        {"blocks", "2058"}}) {
    diagnostic_msgs::KeyValue kv;
    kv.key = k;
    kv.value = v;
    msg.values.push_back(kv);
  }
  NodeHealth health;
  ASSERT_TRUE(FromRos(msg, 99.0, &health).ok());
  EXPECT_EQ(health.level, HealthLevel::kWarn);
  ASSERT_EQ(health.rates_hz.size(), 1u);
  ASSERT_EQ(health.dropped.size(), 1u);
  ASSERT_EQ(health.values.size(), 1u);
  EXPECT_DOUBLE_EQ(health.stamp_s, 99.0);
  diagnostic_msgs::DiagnosticStatus back;
  ToRos(ThroughLcm(health), &back);
  EXPECT_EQ(back, msg);

  msg.level = 7;
  EXPECT_FALSE(FromRos(msg, 0.0, &health).ok());
  msg.level = 0;
  msg.name.clear();
  EXPECT_FALSE(FromRos(msg, 0.0, &health).ok());
}

TEST(RosConversions, PathIsSummarisedAndSubsampled) {
  nav_msgs::Path msg;
  msg.header.frame_id = "map";
  for (int i = 0; i <= 100; ++i) {
    geometry_msgs::PoseStamped p;
    p.pose.position.x = 0.1 * i;  // 10 m straight
    p.pose.orientation = Yaw(0.01 * i);
    msg.poses.push_back(p);
  }
  PlanSummary plan;
  ASSERT_TRUE(FromRos(msg, 11, &plan).ok());
  EXPECT_EQ(plan.total_poses, 101);
  EXPECT_NEAR(plan.length_m, 10.0, 1e-9);
  ASSERT_EQ(plan.poses.size(), 11u);
  EXPECT_DOUBLE_EQ(plan.poses.front().x_m, 0.0);
  EXPECT_NEAR(plan.poses[5].x_m, 5.0, 1e-9);
  EXPECT_NEAR(plan.poses.back().x_m, 10.0, 1e-9);
  EXPECT_NEAR(plan.poses.back().yaw_rad, 1.0, 1e-12);
  const PlanSummary wire = ThroughLcm(plan);
  nav_msgs::Path back;
  ToRos(wire, &back);
  ASSERT_EQ(back.poses.size(), 11u);
  EXPECT_NEAR(back.poses[10].pose.position.x, 10.0, 1e-9);
  msg.poses[50].pose.position.y = kNaN;
  const Status s = FromRos(msg, 11, &plan);
  EXPECT_NE(s.message().find("path pose 50 of 101"), std::string::npos) << s.message();
  EXPECT_TRUE(FromRos(nav_msgs::Path(), 11, &plan).ok()) << "an empty plan is a plan";
  EXPECT_EQ(plan.total_poses, 0);
}

TEST(RosConversions, NbvRoundTripsAndNanIsRefused) {
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = ros::Time(5.0);
  msg.header.frame_id = "map";
  msg.pose.position.x = 3.0;
  msg.pose.position.y = 4.0;
  msg.pose.position.z = 1.0;
  msg.pose.orientation = Yaw(1.25);
  NbvTarget nbv;
  ASSERT_TRUE(FromRos(msg, &nbv).ok());
  geometry_msgs::PoseStamped back;
  ToRos(ThroughLcm(nbv), &back);
  EXPECT_EQ(back.header, msg.header);
  EXPECT_DOUBLE_EQ(back.pose.position.z, 1.0);
  EXPECT_NEAR(back.pose.orientation.z, msg.pose.orientation.z, 1e-12);
  msg.pose.position.x = kNaN;
  EXPECT_FALSE(FromRos(msg, &nbv).ok());
}

TEST(RosConversions, StatusesAndObjectsRoundTrip) {
  asu_msgs::FusionStatus f;
  f.header.stamp = ros::Time(1.0);
  f.frames_integrated = 300;
  f.frames_dropped = 2;
  f.pixels_skipped_last = 7;
  f.num_blocks = 2058;
  f.max_blocks = 100000;
  f.changed_blocks_last = 40;
  f.integrate_ms_last = 2.5;
  f.last_error = "no transform";
  FusionStats fs;
  ASSERT_TRUE(FromRos(f, &fs).ok());
  asu_msgs::FusionStatus f2;
  ToRos(ThroughLcm(fs), &f2);
  EXPECT_EQ(f2, f);

  asu_msgs::OccupancyStatus o;
  o.header.stamp = ros::Time(2.0);
  o.frames_inserted = 299;
  o.frames_dropped = 1;
  o.num_occupied = 1000;
  o.num_free = 50000;
  o.num_frontier = 300;
  o.total_entropy_nats = 123.5;
  o.mean_entropy_nats = 0.25;
  o.insert_ms_last = 13.0;
  o.last_error = "stale frame";
  OccupancyStats os;
  ASSERT_TRUE(FromRos(o, &os).ok());
  asu_msgs::OccupancyStatus o2;
  ToRos(ThroughLcm(os), &o2);
  EXPECT_EQ(o2, o);

  asu_msgs::SemanticStatus s;
  s.header.stamp = ros::Time(3.0);
  s.update_count = 5;
  s.tsdf_messages = 100;
  s.surface_voxels = 4000;
  s.voxels_per_class.assign(17, 0);
  s.voxels_per_class[1] = 4000;
  s.total_entropy_nats = 99.0;
  s.total_ms = 50.0;
  s.changes_gated = 12;
  s.changes_gated_total = 345;
  s.num_objects = 3;
  SemanticStats ss;
  ASSERT_TRUE(FromRos(s, &ss).ok());
  asu_msgs::SemanticStatus s2;
  ToRos(ThroughLcm(ss), &s2);
  EXPECT_EQ(s2, s) << "every field set here is carried";

  asu_msgs::SemanticObjects objects;
  objects.header.stamp = ros::Time(4.0);
  objects.header.frame_id = "map";
  asu_msgs::SemanticObject chair;
  chair.id = 3;
  chair.class_id = 6;
  chair.class_name = "chair";
  chair.confidence = 0.5f;
  chair.num_voxels = 120;
  chair.box_min_m.x = 1.0;
  chair.box_max_m.z = 0.9;
  chair.centroid_m.y = 2.0;
  objects.objects.push_back(chair);
  ObjectList list;
  ASSERT_TRUE(FromRos(objects, &list).ok());
  asu_msgs::SemanticObjects back;
  ToRos(ThroughLcm(list), &back);
  EXPECT_EQ(back.objects, objects.objects);
  EXPECT_EQ(back.header, objects.header);

  asu_msgs::CollisionEvent c;
  c.header.stamp = ros::Time(6.0);
  c.header.frame_id = "map";
  c.position.x = 1.0;
  c.instance_id = 4;
  c.class_id = 8;
  c.object_name = "table_4";
  c.total_collisions = 2;
  Collision cs;
  ASSERT_TRUE(FromRos(c, &cs).ok());
  asu_msgs::CollisionEvent c2;
  ToRos(ThroughLcm(cs), &c2);
  EXPECT_EQ(c2, c);
}

TEST(RosConversions, RefereeScoreRoundTripsAndBadOnesAreRefused) {
  asu_msgs::ExplorationScore m;
  m.header.stamp = ros::Time(250.5);
  m.header.frame_id = "map";
  m.gt_voxels = 9000;
  m.observed_voxels = 8307;
  m.correct_voxels = 7001;
  m.observed_fraction = 8307.0 / 9000.0;
  m.correct_fraction = 7001.0 / 9000.0;
  m.voxel_accuracy = 7001.0 / 8307.0;
  m.labelled_voxels = 12345;
  m.objects_total = 9;
  m.objects_identified = 5;
  m.distance_m = 12.25;
  m.time_s = 150.5;
  m.collisions = 2;
  RefereeScore score;
  ASSERT_TRUE(FromRos(m, &score).ok());
  asu_msgs::ExplorationScore back;
  ToRos(ThroughLcm(score), &back);
  EXPECT_EQ(back, m) << "every field is carried";

  asu_msgs::ExplorationScore bad = m;
  bad.voxel_accuracy = kNaN;
  EXPECT_FALSE(FromRos(bad, &score).ok());
  bad = m;
  bad.distance_m = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(FromRos(bad, &score).ok());
  bad = m;
  bad.correct_voxels = 8308;  // more correct than observed
  const Status s = FromRos(bad, &score);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not nested"), std::string::npos) << s.message();
  EXPECT_DOUBLE_EQ(score.time_s, 150.5) << "out untouched by a refusal";
}

TEST(RosConversions, OccupancyGridRoundTripsAndBadOnesAreRefused) {
  nav_msgs::OccupancyGrid g;
  g.header.stamp = ros::Time(7.0);
  g.header.frame_id = "map";
  g.info.resolution = 0.05f;
  g.info.width = 30;
  g.info.height = 20;
  g.info.origin.position.x = -1.5;
  g.info.origin.position.y = -0.5;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(600, -1);
  for (int i = 100; i < 400; ++i) g.data[i] = i % 30 == 0 ? 100 : 0;
  Grid2d grid;
  ASSERT_TRUE(FromRos(g, &grid).ok());
  nav_msgs::OccupancyGrid back;
  ToRos(ThroughLcm(grid), &back);
  EXPECT_EQ(back.data, g.data);
  EXPECT_EQ(back.info.width, 30u);
  EXPECT_FLOAT_EQ(back.info.resolution, 0.05f);
  EXPECT_DOUBLE_EQ(back.info.origin.position.x, -1.5);
  g.data.pop_back();
  const Status s = FromRos(g, &grid);
  EXPECT_NE(s.message().find("30x20 has 599 cells"), std::string::npos) << s.message();
  g.data.push_back(0);
  g.info.resolution = 0.0f;
  EXPECT_FALSE(FromRos(g, &grid).ok());
}

}  // namespace
}  // namespace asu::telemetry::ros_conv
