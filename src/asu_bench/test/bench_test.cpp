// The exploration benchmark: options and shards, metrics with known answers on the hand-made tiny
// room, and determinism of a run.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "asu_bench/bench_run.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/observable_surface.h"

namespace asu::bench {
namespace {

const std::string kTinyRoom = std::string(ASU_BENCH_TEST_DIR) + "/scenes/tiny_room.yaml";

BenchOptions TinyOptions(double max_sim_time_s) {
  BenchOptions o;
  o.scenes = 0;
  o.scene_files = {kTinyRoom};
  o.methods = {Method::kOurs};
  o.max_sim_time_s = max_sim_time_s;
  o.model_path = ASU_BENCH_DEFAULT_MODEL;
  return o;
}

std::shared_ptr<semantic::SemanticModel> Model() {
  semantic::SemanticModelConfig mc;
  mc.path = ASU_BENCH_DEFAULT_MODEL;
  mc.num_threads = 1;
  std::unique_ptr<semantic::SemanticModel> m;
  EXPECT_TRUE(semantic::SemanticModel::Load(mc, &m).ok());
  return m;
}

// The columns of metrics.csv that do not come from the wall clock.
std::string DeterministicColumns(const std::string& row) {
  std::stringstream in(row);
  std::string field, out;
  for (int col = 0; std::getline(in, field, ','); ++col) {
    if (col == 4 || col >= 19) continue;  // time_s, the *_ms columns
    out += field + ",";
  }
  return out;
}

TEST(BenchOptions, ParsesAndNamesTheBadOption) {
  BenchOptions o;
  o.model_path = "m.onnx";
  ASSERT_TRUE(ParseBenchArgs({"--scenes", "3", "--seed", "7", "--methods", "dijkstra,ours"}, &o).ok());
  EXPECT_EQ(o.scenes, 3);
  EXPECT_EQ(o.seed, 7u);
  ASSERT_EQ(o.methods.size(), 2u);
  EXPECT_EQ(o.methods[0], Method::kOurs);  // report order, whatever the order given
  const std::vector<SceneSpec> scenes = SceneSet(o);
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_EQ(scenes[2].id, "house_s9");
  const std::map<std::vector<std::string>, std::string> bad = {
      {{"--scenes", "x"}, "--scenes"},       {{"--methods", "a_star"}, "--methods"},
      {{"--shard", "3/2"}, "--shard"},       {{"--camera-rate", "0"}, "--camera-rate"},
      {{"--min-area", "300"}, "--min-area"}, {{"--frobnicate", "1"}, "--frobnicate"},
      {{"--jobs", "0"}, "--jobs"},           {{"--scene", "/no/such.yaml"}, "--scene"},
      {{"--max-sim-time"}, "--max-sim-time"}};
  for (const auto& [args, name] : bad) {
    BenchOptions b;
    b.model_path = "m.onnx";
    const Status s = ParseBenchArgs(args, &b);
    EXPECT_FALSE(s.ok()) << args[0];
    EXPECT_NE(s.message().find(name), std::string::npos) << s.message();
  }
}

TEST(BenchOptions, CommandLineNamesNoFolderOfTheMachine) {
  const std::vector<std::string> args{"--out",      "/work/main/out/bench_s9", "--world",
                                      "/work/shared/worlds/b.world", "--run", "7",
                                      "--model",    "/opt/models/m.onnx",      "--jobs", "2"};
  EXPECT_EQ(PortableCommandLine(args, "/work/main"),
            "asu_bench --out out/bench_s9 --world ../shared/worlds/b.world --model "
            "/opt/models/m.onnx --jobs 2");
  EXPECT_EQ(PortableCommandLine({"--out", "/work/main/"}, "/work/main/"), "asu_bench --out .");
  EXPECT_EQ(PortableCommandLine({"--out", "rel/x"}, "/work/main"), "asu_bench --out rel/x");
  EXPECT_EQ(PortableCommandLine({"--out", "/w/x"}, ""), "asu_bench --out /w/x");
  EXPECT_EQ(PortablePath("/work/main/out", "/work/main/"), "out");
  EXPECT_EQ(PortablePath("/work/x/../main/out", "/work/main"), "out");
  EXPECT_EQ(PortablePath("/work", "/work/main"), "/work");
}

TEST(BenchOptions, ShardsPartitionTheSweep) {
  BenchOptions o;
  o.scenes = 5;
  o.model_path = "m.onnx";
  const std::vector<RunSpec> all = AllRuns(o);
  ASSERT_EQ(all.size(), 30u);
  std::map<std::string, int> seen;
  for (int i = 1; i <= 4; ++i) {
    o.shard_index = i;
    o.shard_count = 4;
    for (const RunSpec& r : ShardRuns(o)) ++seen[r.id()];
  }
  ASSERT_EQ(seen.size(), all.size());
  for (const RunSpec& r : all) EXPECT_EQ(seen[r.id()], 1) << r.id();
}

TEST(BenchOptions, EachBaselineChangesOneThing) {
  const planner::ExplorationConfig ours;
  for (Method m : AllMethods()) {
    const planner::ExplorationConfig c = PlannerConfigFor(m, ours);
    const int changes = (c.objective != ours.objective) +
                        (c.lattice.path_mode != ours.lattice.path_mode) +
                        (c.lattice.camera_mode != ours.lattice.camera_mode);
    EXPECT_EQ(changes, m == Method::kOurs ? 0 : 1) << MethodName(m);
  }
}

TEST(RunMetrics, HandLabelledTinyRoomGivesTheKnownScore) {
  // Every ground-truth voxel labelled: the table's with its class, the rest "unlabeled" (never
  // correct). Then observed = all, correct = the table's voxels, 1 of the 2 objects identified.
  BenchOptions o = TinyOptions(10.0);
  RunSpec run{SceneSet(o)[0], Method::kOurs};
  sim::Scene scene;
  ASSERT_TRUE(LoadRunScene(run, o, &scene).ok());
  const sim::GroundTruthGrid gt = sim::ComputeGroundTruth(scene);
  std::map<BlockIndex, sim::CoverageEvaluator::BlockLabels, fusion::BlockIndexLess> blocks;
  std::uint64_t table = 0;
  for (const sim::LabeledVoxel& v : gt.voxels) {
    const BlockIndex b = BlockIndexOf(v.index, 8);
    const VoxelIndex local = v.index - b * 8;
    const bool is_table = v.instance_id == 4;
    table += is_table;
    blocks[b].emplace_back(static_cast<std::uint16_t>(local.x() + 8 * (local.y() + 8 * local.z())),
                           is_table ? v.class_id : ClassId{0});
  }
  ASSERT_GT(table, 100u);
  LabelTracker tracker(gt, sim::CoverageConfig());
  for (const auto& [b, labels] : blocks) ASSERT_TRUE(tracker.setLabels(b, labels).ok());
  MetricsRow row;
  row.sample = 3;
  row.loop.sim_time_s = 15.0;
  row.loop.planning_wait_ms = 250.0;
  row.loop.distance_m = 5.0;
  row.loop.entropy_nats = 1.5;
  row.loop.planner_state = "moving";
  row.score = tracker.score();
  EXPECT_EQ(row.score.gt_voxels, gt.voxels.size());
  EXPECT_EQ(row.score.observed_voxels, gt.voxels.size());
  EXPECT_EQ(row.score.correct_voxels, table);
  EXPECT_EQ(row.score.objects_total, 2u);  // the table and the cabinet (walls and floor are not objects)
  EXPECT_EQ(row.score.objects_identified, 1u);
  EXPECT_DOUBLE_EQ(row.timeS(), 15.25);
  const std::string csv = MetricsCsvRow("tiny_room", "ours", row);
  std::stringstream expected;
  expected << "tiny_room,ours,3,15,15.250000,5," << gt.voxels.size() << "," << table << ","
           << gt.voxels.size() << "," << gt.voxels.size() << ",";
  EXPECT_EQ(csv.substr(0, expected.str().size()), expected.str());
  EXPECT_NE(csv.find(",1,2,1.5,0,0,0,0,moving,"), std::string::npos) << csv;
}

TEST(BenchRun, TinyRoomRunHasConsistentMetricsAndIsDeterministic) {
  BenchOptions o = TinyOptions(20.0);
  RunSpec run{SceneSet(o)[0], Method::kOurs};
  std::vector<std::vector<std::string>> csvs;
  RunResult first;
  for (int k = 0; k < 2; ++k) {
    sim::Scene scene;
    ASSERT_TRUE(LoadRunScene(run, o, &scene).ok());
    RunResult r = ExecuteRun(run, o, std::move(scene), Model(), nullptr);
    std::vector<std::string> rows;
    for (const MetricsRow& row : r.rows) rows.push_back(DeterministicColumns(MetricsCsvRow("s", "m", row)));
    csvs.push_back(rows);
    if (k == 0) first = std::move(r);
  }
  EXPECT_EQ(csvs[0], csvs[1]);  // bit for bit, but for the wall-clock columns

  // Known answers of the tiny room: samples every 5 s from 0 to 20 s, the ground truth the
  // observable-surface rule gives, two objects, nothing seen at t = 0.
  sim::Scene scene;
  ASSERT_TRUE(LoadRunScene(run, o, &scene).ok());
  const sim::GroundTruthGrid gt = sim::ObservableGroundTruth(
      scene, sim::ComputeGroundTruth(scene), sim::RobotConfig(), sim::RenderConfig(),
      sim::ObservableConfig());
  ASSERT_EQ(first.rows.size(), 5u);
  for (std::size_t i = 0; i < first.rows.size(); ++i) {
    const MetricsRow& r = first.rows[i];
    EXPECT_NEAR(r.loop.sim_time_s, 5.0 * i, 1e-6);
    EXPECT_EQ(r.score.gt_voxels, gt.voxels.size());
    EXPECT_EQ(r.score.objects_total, 2u);
    EXPECT_LE(r.score.correct_voxels, r.score.observed_voxels);
    EXPECT_LE(r.score.observed_voxels, r.score.gt_voxels);
    if (r.score.observed_voxels > 0) {
      EXPECT_DOUBLE_EQ(r.score.accuracy(), static_cast<double>(r.score.correct_voxels) /
                                               static_cast<double>(r.score.observed_voxels));
    }
    EXPECT_NEAR(r.loop.entropy_nats, r.loop.semantic_entropy_nats + 0.3 * r.loop.geometric_entropy_nats, 1e-6);
    if (i > 0) {
      EXPECT_GE(r.loop.distance_m, first.rows[i - 1].loop.distance_m);
    }
  }
  EXPECT_EQ(first.rows[0].score.observed_voxels, 0u);
  EXPECT_EQ(first.rows[0].loop.distance_m, 0.0);
  // After 20 s (a full initial turn and a first move) most of the small room is seen.
  EXPECT_GT(first.rows.back().score.observedFraction(), 0.6);
  // time = simulated time + the wall time of every replanning.
  double wait_ms = 0.0;
  for (double ms : first.summary["replan_ms"]) wait_ms += ms;
  EXPECT_GT(first.summary["replan_ms"].size(), 0u);
  EXPECT_NEAR(first.rows.back().timeS(), 20.0 + wait_ms / 1000.0, 1e-9);
  EXPECT_EQ(first.summary["end"]["state"], "time_limit");
  EXPECT_EQ(first.summary["objects_total"], 2);
}

}  // namespace
}  // namespace asu::bench
