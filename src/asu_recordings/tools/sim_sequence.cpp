#include "sim_sequence.h"

#include <fstream>
#include <iomanip>

#include "asu_recordings/intrinsics_io.h"
#include "asu_recordings/sequence_writer.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/renderer.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/scene_source.h"
#include "asu_sim/survey_trajectory.h"

namespace asu::recordings {

Status SimSequenceConfig::validate() const {
  if (directory.empty()) return Status::Error("directory is required");
  if (frames < 1) return Status::Error("frames must be >= 1");
  if (!(step_m > 0.0)) return Status::Error("step_m must be > 0");
  if (!(frame_rate_hz > 0.0)) return Status::Error("frame_rate_hz must be > 0");
  sim::DepthNoiseModel model;
  if (!sim::DepthNoiseModelFromName(noise, &model))
    return Status::Error("unknown noise model " + noise);
  return Status::Ok();
}

Status WriteSimSequence(const SimSequenceConfig& config, SimSequence* written) {
  if (Status s = config.validate(); !s.ok()) return s;
  sim::SceneRequest request;
  request.seed = config.seed;
  request.house.min_rooms = 2;
  request.house.max_rooms = 3;
  request.house.min_floor_area_m2 = std::min(20.0, config.floor_area_m2);
  request.house.target_floor_area_m2 = config.floor_area_m2;
  sim::Scene scene;
  std::vector<std::string> report;
  if (Status s = sim::LoadSceneFromRequest(request, &scene, &report); !s.ok()) return s;
  sim::SurveyConfig survey;
  survey.num_frames = config.frames;
  survey.step_m = config.step_m;
  survey.seed = config.seed;
  // The survey keeps 0.35 m from obstacles; a small house may not have that around its start
  // pose, so the clearance is relaxed step by step down to the robot's own margin.
  std::vector<sim::SurveyPose> poses;
  Status survey_status = Status::Error("no survey");
  for (double clearance_m : {0.35, 0.25, 0.15}) {
    survey.clearance_m = clearance_m;
    poses.clear();
    survey_status = sim::MakeSurveyTrajectory(scene, sim::RobotConfig(), survey, &poses);
    if (survey_status.ok()) break;
  }
  if (!survey_status.ok()) return Status::Error("survey trajectory: " + survey_status.message());
  sim::RenderConfig render;
  sim::DepthNoiseModelFromName(config.noise, &render.noise.model);
  render.noise.seed = config.seed;
  if (Status s = render.validate(); !s.ok()) return s;
  sim::Renderer renderer(scene, render);
  SequenceWriter writer;
  if (Status s = writer.open(config.format, config.directory); !s.ok()) return s;
  const int w = render.camera.width_px, h = render.camera.height_px;
  // Looking down: a rotation about the optical x axis that turns z (forward) towards +y (down).
  const Isometry3d pitch(Eigen::AngleAxisd(-config.pitch_down_rad, Vector3d::UnitX()));
  SimSequence out;
  sim::RenderedFrame rendered;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Isometry3d T_map_optical = poses[i].T_map_optical * pitch;
    renderer.render(T_map_optical, &rendered);
    RgbdFrame f;
    f.stamp_s = 1000.0 + static_cast<double>(i) / config.frame_rate_hz;
    f.depth_m = cv::Mat(h, w, CV_32FC1, rendered.depth_m.data()).clone();
    f.rgb = cv::Mat(h, w, CV_8UC3, rendered.rgb.data()).clone();
    f.T_world_camera = config.T_world_map * T_map_optical;
    f.has_pose = true;
    if (Status s = writer.add(f); !s.ok()) return s;
    out.T_world_camera.push_back(f.T_world_camera);
    out.stamp_s.push_back(f.stamp_s);
  }
  if (Status s = writer.close(); !s.ok()) return s;
  if (Status s = WriteOpen3dIntrinsics(config.directory + "/camera_intrinsic.json", render.camera);
      !s.ok()) {
    return s;
  }
  if (config.write_ground_truth) {
    if (Status s = sim::SaveGroundTruthPly(sim::ComputeGroundTruth(scene),
                                           config.directory + "/ground_truth.ply");
        !s.ok()) {
      return s;
    }
  }
  std::ofstream info(config.directory + "/sim_sequence.txt");
  const Eigen::Quaterniond q(config.T_world_map.linear());
  const Vector3d t = config.T_world_map.translation();
  info << std::setprecision(12) << "# written by asu_sim_recording from asu_sim\nseed "
       << config.seed << "\nformat " << FormatName(config.format) << "\nframes " << poses.size()
       << "\nT_world_map " << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
       << ' ' << q.z() << ' ' << q.w() << "\nscene";
  for (const std::string& line : report) info << ' ' << line;
  info << '\n';
  if (!info) return Status::Error("cannot write " + config.directory + "/sim_sequence.txt");
  if (written != nullptr) *written = std::move(out);
  return Status::Ok();
}

}  // namespace asu::recordings
