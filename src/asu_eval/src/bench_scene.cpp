#include "asu_eval/bench_scene.h"

#include <algorithm>
#include <cmath>

#include "asu_eval/camera_motion.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_sim/class_map.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/kinect_sensor.h"
#include "asu_sim/navigability.h"
#include "asu_sim/scene_source.h"
#include "asu_sim/world_loader.h"

namespace asu::semantic {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Status SeedError(std::uint32_t seed, const std::string& what) {
  return Status::Error("seed " + std::to_string(seed) + ": " + what);
}

// Start placement, trajectory and renderer of a loaded scene; `what` names it in errors.
Status Survey(const DatasetExportConfig& config, std::uint32_t seed, const std::string& what,
              BenchScene* out) {
  const sim::SurveyConfig survey = BenchSurveyConfig(config, seed);
  if (Status s = survey.validate(); !s.ok())
    return Status::Error(what + ": survey: " + s.message());
  const sim::RobotConfig robot;
  out->start_moved_m = PlaceSurveyStart(robot, survey, &out->scene);
  if (out->start_moved_m < 0.0) {
    return Status::Error(what + ": survey: no free space with clearance " +
                         std::to_string(survey.clearance_m) + " m");
  }
  out->poses.clear();
  if (Status s = sim::MakeSurveyTrajectory(out->scene, robot, survey, &out->poses); !s.ok()) {
    return Status::Error(what + ": survey trajectory: " + s.message());
  }
  // The camera the dataset asks for: the survey's own, or a hand-held one along its path.
  CameraMotion camera_motion(config.camera_motion, seed);
  for (sim::SurveyPose& pose : out->poses) {
    pose.T_map_optical = camera_motion.next(pose.T_map_optical);
  }
  out->render = DatasetRenderConfig(config, seed);
  if (Status s = out->render.validate(); !s.ok()) {
    return Status::Error(what + ": render: " + s.message());
  }
  return Status::Ok();
}

}  // namespace

sim::SurveyConfig BenchSurveyConfig(const DatasetExportConfig& config, std::uint32_t seed) {
  sim::SurveyConfig survey;
  survey.num_frames = config.frames;
  survey.seed = seed;
  survey.step_m = config.step_m;
  survey.clearance_m = config.survey_clearance_m;
  return survey;
}

Status MakeHouseBenchScene(const DatasetExportConfig& config, std::uint32_t seed, BenchScene* out) {
  return MakeHouseBenchScene(config, seed, sim::HouseConfig(), out);
}

Status MakeHouseBenchScene(const DatasetExportConfig& config, std::uint32_t seed,
                           const sim::HouseConfig& base, BenchScene* out) {
  *out = BenchScene();
  out->target_floor_area_m2 = FloorAreaForSeed(seed, config.area_min_m2, config.area_max_m2);
  sim::HouseConfig house = base;
  house.min_floor_area_m2 = config.area_min_m2;
  house.max_floor_area_m2 = config.area_max_m2;
  house.target_floor_area_m2 = out->target_floor_area_m2;
  if (Status s = house.validate(); !s.ok()) return SeedError(seed, "house: " + s.message());
  if (Status s = sim::GenerateHouse(house, seed, &out->scene); !s.ok()) {
    return SeedError(seed, "house generation: " + s.message());
  }
  out->report.push_back("generated house seed " + std::to_string(seed) + ": " +
                        std::to_string(out->scene.rooms.size()) + " rooms, " +
                        std::to_string(out->scene.objects.size()) + " objects");
  return Survey(config, seed, "seed " + std::to_string(seed), out);
}

Status MakeWorldBenchScene(const std::string& path, const DatasetExportConfig& config,
                           std::uint32_t seed, BenchScene* out) {
  *out = BenchScene();
  if (EndsWith(path, ".world") || EndsWith(path, ".sdf")) {
    sim::ClassMap class_map;
    if (Status s = sim::ClassMap::Load(sim::DefaultClassMapPath(), &class_map); !s.ok()) return s;
    sim::WorldLoadReport report;
    if (Status s = sim::LoadGazeboWorld(path, class_map, sim::WorldLoadOptions(), &out->scene,
                                        &report);
        !s.ok()) {
      return s;
    }
    out->report.push_back("loaded world " + path + ": " + std::to_string(report.models_loaded) +
                          " models, " + std::to_string(report.parts_loaded) + " parts");
    for (const std::string& f : report.fallbacks) out->report.push_back("fallback: " + f);
    for (const std::string& w : report.warnings) out->report.push_back("warning: " + w);
    for (const std::string& k : report.skipped) out->report.push_back("skipped: " + k);
    out->load_skipped = static_cast<int>(report.skipped.size());
    out->load_warnings = static_cast<int>(report.warnings.size());
    out->load_fallbacks = static_cast<int>(report.fallbacks.size());
    if (out->scene.objects.empty()) return Status::Error(path + ": the scene has no objects");
  } else {
    sim::SceneRequest request;
    request.path = path;
    if (Status s = sim::LoadSceneFromRequest(request, &out->scene, &out->report); !s.ok()) {
      return s;
    }
  }
  return Survey(config, seed, path, out);
}

Status FuseWholeSurvey(const BenchScene& scene, fusion::TsdfVolume* volume) {
  return FuseWholeSurvey(scene, volume, SurveyFrameCallback());
}

Status FuseWholeSurvey(const BenchScene& scene, fusion::TsdfVolume* volume,
                       const SurveyFrameCallback& on_frame) {
  sim::Renderer renderer(scene.scene, sim::RendererConfigFor(scene.render));
  const std::unique_ptr<sim::KinectSensor> kinect = sim::MakeKinectSensor(scene.render);
  fusion::TsdfIntegrator integrator;
  sim::RenderedFrame frame;
  for (std::size_t i = 0; i < scene.poses.size(); ++i) {
    const Isometry3d& T_map_optical = scene.poses[i].T_map_optical;
    renderer.render(T_map_optical, &frame);
    if (kinect) kinect->apply(scene.render.camera, &frame);
    const DepthImageView depth{frame.width_px, frame.height_px, frame.depth_m.data()};
    const fusion::ColorImageView color{frame.width_px, frame.height_px, frame.rgb.data()};
    fusion::IntegrationResult result;
    if (Status s = integrator.integrate(depth, &color, scene.render.camera, T_map_optical, volume,
                                        &result);
        !s.ok()) {
      return Status::Error("frame " + std::to_string(i) + ": " + s.message());
    }
    if (on_frame) {
      if (Status s = on_frame(static_cast<int>(i), frame, T_map_optical); !s.ok()) return s;
    }
  }
  return Status::Ok();
}

}  // namespace asu::semantic
