#include "asu_eval/image_dataset_export.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "asu_core/timing.h"
#include "asu_eval/bench_scene.h"
#include "asu_eval/dataset_settings.h"
#include "asu_eval/npy_writer.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/kinect_sensor.h"
#include "asu_sim/survey_trajectory.h"

namespace asu::semantic {

namespace fs = std::filesystem;

Status ImageDatasetConfig::validate() const {
  if (every < 1) return Status::Error("every: must be >= 1, not " + std::to_string(every));
  DatasetExportConfig checked = dataset;  // its snapshot frames are not used here
  checked.snapshot_frames = {dataset.frames};
  return checked.validate();
}

std::string ImageSeedDir(const ImageDatasetConfig& config, std::uint32_t seed) {
  return (fs::path(config.dataset.out_dir) / config.dataset.split / ("s" + std::to_string(seed)))
      .string();
}

PinholeCamera DownsampledCamera(const PinholeCamera& camera, int factor) {
  PinholeCamera c = camera;
  c.width_px = camera.width_px / factor;
  c.height_px = camera.height_px / factor;
  c.fx_px = camera.fx_px / factor;
  c.fy_px = camera.fy_px / factor;
  c.cx_px = (camera.cx_px + 0.5) / factor - 0.5;
  c.cy_px = (camera.cy_px + 0.5) / factor - 0.5;
  return c;
}

Status DownsampleFrame(const sim::RenderedFrame& frame, int factor, std::vector<std::uint8_t>* rgb,
                       std::vector<std::uint8_t>* label) {
  const int w = frame.width_px, h = frame.height_px;
  if (factor < 1 || w <= 0 || h <= 0 || w % factor != 0 || h % factor != 0) {
    return Status::Error("frame of " + std::to_string(w) + "x" + std::to_string(h) +
                         " px is not a multiple of " + std::to_string(factor));
  }
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (frame.rgb.size() != 3 * n || frame.class_id.size() != n) {
    return Status::Error("frame buffers do not match its size");
  }
  const int ow = w / factor, oh = h / factor;
  rgb->assign(static_cast<std::size_t>(3) * ow * oh, 0);
  // cv::Mat headers over the buffers (no copy); resize writes straight into *rgb.
  const cv::Mat in(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat out(oh, ow, CV_8UC3, rgb->data());
  cv::resize(in, out, cv::Size(ow, oh), 0.0, 0.0, cv::INTER_AREA);
  if (out.data != rgb->data()) return Status::Error("cv::resize reallocated its output");

  label->assign(static_cast<std::size_t>(ow) * oh, 0);
  std::array<int, kNumClasses> count{};
  for (int v = 0; v < oh; ++v) {
    for (int u = 0; u < ow; ++u) {
      count.fill(0);
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint16_t* row = &frame.class_id[(static_cast<std::size_t>(v) * factor + dy) * w];
        for (int dx = 0; dx < factor; ++dx) {
          const std::uint16_t c = row[u * factor + dx];
          if (c >= kNumClasses) {
            return Status::Error("class id " + std::to_string(c) + " at pixel (" +
                                 std::to_string(u * factor + dx) + ", " +
                                 std::to_string(v * factor + dy) + ") is not in the catalog");
          }
          ++count[c];
        }
      }
      // max_element returns the first maximum: ties go to the lower id.
      (*label)[static_cast<std::size_t>(v) * ow + u] =
          static_cast<std::uint8_t>(std::max_element(count.begin(), count.end()) - count.begin());
    }
  }
  return Status::Ok();
}

namespace {

Status SeedError(std::uint32_t seed, const std::string& what) {
  return Status::Error("seed " + std::to_string(seed) + ": " + what);
}

nlohmann::json CameraJson(const PinholeCamera& c) {
  return {{"width_px", c.width_px}, {"height_px", c.height_px}, {"fx_px", c.fx_px},
          {"fy_px", c.fy_px},       {"cx_px", c.cx_px},         {"cy_px", c.cy_px}};
}

// Every setting the files depend on: an existing folder must match them to be reused.
nlohmann::json ImageSettingsJson(const ImageDatasetConfig& config, std::uint32_t seed,
                                 const PinholeCamera& camera) {
  nlohmann::json j = DatasetSettingsJson(config.dataset, seed);
  j["format"] = kImageDatasetFormat;
  j["kind"] = "images";
  j["every"] = config.every;
  j["downsample"] = kImageDownsample;
  j["camera"] = CameraJson(camera);
  return j;
}

Status WriteImages(const fs::path& dir, const std::vector<int>& frames,
                   const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& label,
                   const std::vector<float>& poses, int width, int height) {
  const std::size_t f = frames.size(), w = width, h = height;
  Status s = WriteNpy((dir / "rgb.npy").string(), {f, h, w, 3}, rgb);
  if (s.ok()) s = WriteNpy((dir / "label.npy").string(), {f, h, w}, label);
  if (s.ok()) s = WriteNpy((dir / "frames.npy").string(), {f}, std::vector<std::int32_t>(
                                                                 frames.begin(), frames.end()));
  if (s.ok()) s = WriteNpy((dir / "T_map_optical.npy").string(), {f, 4, 4}, poses);
  return s;
}

}  // namespace

Status ExportSceneImages(const ImageDatasetConfig& config_in, std::uint32_t seed,
                         ImageExportSummary* summary) {
  Stopwatch watch;
  *summary = ImageExportSummary();
  summary->seed = seed;
  if (Status s = config_in.validate(); !s.ok()) return s;
  ImageDatasetConfig config = config_in;
  DatasetExportConfig& dataset = config.dataset;
  if (!dataset.model_library_dir.empty() && !dataset.model_library) {
    if (Status s = LoadDatasetModelLibrary(&dataset, nullptr); !s.ok()) {
      return SeedError(seed, s.message());
    }
  }
  const sim::RenderConfig render_config = DatasetRenderConfig(dataset, seed);
  if (Status s = render_config.validate(); !s.ok()) return SeedError(seed, "render: " + s.message());
  const PinholeCamera small = DownsampledCamera(render_config.camera, kImageDownsample);
  const nlohmann::json settings = ImageSettingsJson(config, seed, small);
  const fs::path final_dir = ImageSeedDir(config, seed);
  bool exists = false;
  SnapshotStats unused;
  if (Status s = CheckExistingSnapshot(final_dir.string(), settings, &exists, &unused); !s.ok()) {
    return SeedError(seed, s.message());
  }
  if (exists) {
    summary->skipped = true;
    summary->seconds = watch.elapsedMs() / 1000.0;
    return Status::Ok();
  }

  // The house and the survey exactly as ExportSceneSnapshots makes them.
  BenchScene bench;
  if (Status s = MakeHouseBenchScene(dataset, seed, DatasetHouseConfig(dataset, seed), &bench);
      !s.ok()) {
    return s;
  }
  const sim::Scene& scene = bench.scene;
  const std::vector<sim::SurveyPose>& poses = bench.poses;
  summary->floor_area_m2 = scene.floor_area_m2;
  summary->start_moved_m = bench.start_moved_m;
  const int num_poses = std::min<int>(dataset.frames, static_cast<int>(poses.size()));
  // The renderer's noise changes depth only; the frames between the chosen ones need no render.
  sim::Renderer renderer(scene, sim::RendererConfigFor(render_config));
  summary->scene_seconds = watch.elapsedMs() / 1000.0;

  std::vector<int> frames;
  std::vector<std::uint8_t> rgb, label, frame_rgb, frame_label;
  std::vector<float> pose_values;
  sim::RenderedFrame frame;
  Stopwatch render_watch;
  for (int i = 0; i < num_poses; i += config.every) {
    const Isometry3d& T_map_optical = poses[i].T_map_optical;
    if (!T_map_optical.matrix().allFinite()) {
      return SeedError(seed, "frame " + std::to_string(i) + ": non-finite camera pose");
    }
    renderer.render(T_map_optical, &frame);
    if (Status s = DownsampleFrame(frame, kImageDownsample, &frame_rgb, &frame_label); !s.ok()) {
      return SeedError(seed, "frame " + std::to_string(i) + ": " + s.message());
    }
    rgb.insert(rgb.end(), frame_rgb.begin(), frame_rgb.end());
    label.insert(label.end(), frame_label.begin(), frame_label.end());
    for (std::uint8_t c : frame_label) ++summary->pixels_per_class[c];
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) pose_values.push_back(static_cast<float>(T_map_optical(r, c)));
    }
    frames.push_back(i);
  }
  summary->render_seconds = render_watch.elapsedMs() / 1000.0;
  summary->frames_written = static_cast<int>(frames.size());

  const fs::path tmp_dir = final_dir.parent_path() / ("." + final_dir.filename().string() + ".tmp");
  std::error_code ec;
  fs::remove_all(tmp_dir, ec);
  if (!fs::create_directories(tmp_dir, ec)) {
    return SeedError(seed, tmp_dir.string() + ": cannot create (" + ec.message() + ")");
  }
  if (Status s = WriteImages(tmp_dir, frames, rgb, label, pose_values, small.width_px,
                             small.height_px);
      !s.ok()) {
    return SeedError(seed, s.message());
  }
  nlohmann::json meta = settings;
  meta["survey_poses"] = poses.size();
  meta["num_frames"] = frames.size();
  meta["target_floor_area_m2"] = bench.target_floor_area_m2;
  meta["floor_area_m2"] = scene.floor_area_m2;
  meta["survey_start_moved_m"] = summary->start_moved_m;
  meta["full_camera"] = CameraJson(render_config.camera);
  nlohmann::json per_class = nlohmann::json::object();
  for (ClassId c = 0; c < kNumClasses; ++c) per_class[ClassName(c)] = summary->pixels_per_class[c];
  meta["pixels"] = per_class;
  const fs::path meta_path = tmp_dir / "meta.json";
  {
    std::ofstream out(meta_path);
    out << meta.dump(2) << "\n";
    if (!out) return SeedError(seed, meta_path.string() + ": write failed");
  }
  fs::remove_all(final_dir, ec);  // an incomplete folder (no meta.json)
  fs::rename(tmp_dir, final_dir, ec);
  if (ec) {
    return SeedError(seed, final_dir.string() + ": cannot rename into place (" + ec.message() + ")");
  }
  summary->seconds = watch.elapsedMs() / 1000.0;
  return Status::Ok();
}

}  // namespace asu::semantic
