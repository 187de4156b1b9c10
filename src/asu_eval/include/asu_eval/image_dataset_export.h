// The training frames of the 2-D appearance network (issue #19; asu_semantic/training/
// train_image.py): for one seed, the house and the survey trajectory of asu_semantic_dataset
// (dataset_export.h: the same house config, start placement and trajectory), and every k-th
// frame of it rendered and downsampled by 4 (640x480 -> 160x120), written as one folder:
//   <out_dir>/<split>/s<seed>/
//     rgb.npy            uint8   (F, 120, 160, 3)  R G B, cv::resize INTER_AREA of the render
//     label.npy          uint8   (F, 120, 160)     class id (asu_core/class_catalog.h): the mode
//                                                  of the 4x4 cell's 16 pixels, 0 where nothing
//     frames.npy         int32   (F,)              the frames' indices in the survey (0-based)
//     T_map_optical.npy  float32 (F, 4, 4)         the camera poses the frames were rendered at
//     meta.json          the settings (those of dataset_settings.h plus "every", the image size
//                        and the downsampled intrinsics) and per-class pixel counts
// Only the RGB and class images are written: the depth sensor (--sensor) changes depth alone, so
// it does not change these files (meta.json records it all the same). The folder is written into
// a hidden temporary one and renamed when complete; a folder with meta.json made with the same
// settings is skipped, one made with other settings is an error. The same seed and config give
// byte-identical files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_eval/dataset_export.h"
#include "asu_sim/renderer.h"

namespace asu::semantic {

constexpr int kImageDatasetFormat = 1;
constexpr int kImageDownsample = 4;  // 640x480 -> 160x120

struct ImageDatasetConfig {
  // The house, survey and sensor settings, as asu_semantic_dataset takes them (its
  // snapshot_frames are not used).
  DatasetExportConfig dataset;
  int every = 15;  // frames 0, every, 2 * every, ... < dataset.frames
  Status validate() const;  // names the offending field
};

// The folder of one seed: out_dir/split/s<seed>.
std::string ImageSeedDir(const ImageDatasetConfig& config, std::uint32_t seed);

// The intrinsics of a frame downsampled by factor (pixel (u, v) covers the full image's pixels
// [f u, f u + f) x [f v, f v + f)): f_px / f, (c_px + 0.5) / f - 0.5.
PinholeCamera DownsampledCamera(const PinholeCamera& camera, int factor);

// The frame's RGB downsampled by factor with cv::resize INTER_AREA (rgb: width/factor x
// height/factor x 3 bytes), and its class image by the mode of each factor x factor cell (ties:
// the lower id; a class id above 255 is an error). The frame's sides must be multiples of factor.
Status DownsampleFrame(const sim::RenderedFrame& frame, int factor, std::vector<std::uint8_t>* rgb,
                       std::vector<std::uint8_t>* label);

struct ImageExportSummary {
  std::uint32_t seed = 0;
  bool skipped = false;        // the folder existed with the same settings
  double floor_area_m2 = 0.0;  // of the generated house (0 when skipped)
  double start_moved_m = 0.0;
  int frames_written = 0;
  std::vector<std::size_t> pixels_per_class = std::vector<std::size_t>(kNumClasses, 0);
  double seconds = 0.0;  // wall time, of which:
  double scene_seconds = 0.0;
  double render_seconds = 0.0;
};

// Generates seed's house (config.dataset's library must be loaded or loadable), runs its survey
// trajectory and writes its frames. Errors name the seed (and the frame or file).
Status ExportSceneImages(const ImageDatasetConfig& config, std::uint32_t seed,
                         ImageExportSummary* summary);

}  // namespace asu::semantic
