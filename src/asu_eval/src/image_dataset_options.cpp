#include "asu_eval/image_dataset_options.h"

#include "asu_eval/dataset_options.h"

namespace asu::semantic {

namespace {

constexpr char kUsage[] =
    "usage: asu_semantic_image_dataset --seeds A-B[,C-D,E,...] --split NAME --out DIR\n"
    "                                  [--every 15] [--frames 900]\n"
    "                                  [--area-min-m2 60] [--area-max-m2 250] [--step-m 0.1]\n"
    "                                  [--clearance-m 0.15] [--sensor kinect_v1]\n"
    "                                  [--house-style varied] [--model-library DIR\n"
    "                                  [--library-models G,...] [--library-exclude G,...]\n"
    "                                  [--library-fraction 0.5]]\n"
    "  The training frames of the 2-D appearance network (train_image.py): for every seed the\n"
    "  house and the survey trajectory of asu_semantic_dataset with the same options, and its\n"
    "  frames 0, K, 2K, ... (< --frames) rendered at 640x480 and downsampled by 4, written as\n"
    "  DIR/NAME/s<seed>/{rgb,label,frames,T_map_optical}.npy + meta.json: rgb uint8\n"
    "  (F, 120, 160, 3) by cv::resize INTER_AREA, label uint8 (F, 120, 160) the class id\n"
    "  (asu_core class catalog) that most of the cell's 16 pixels show (ties: the lower id;\n"
    "  0 where nothing is), frames int32 (F,) the survey indices, T_map_optical float32\n"
    "  (F, 4, 4) the camera poses; meta.json records the settings, the 160x120 intrinsics and\n"
    "  per-class pixel counts. Seeds whose folder has a meta.json with the same settings are\n"
    "  skipped (other settings: an error). Deterministic: the same seed and options give\n"
    "  byte-identical files. --sensor and --pose-error-m/--pose-error-deg are accepted and\n"
    "  recorded, but change depth and fusion only, so not these files. See asu_semantic_dataset\n"
    "  --help for the house, library and survey options.\n"
    "  Exit 0 ok, 1 a seed failed, 2 bad arguments.\n";

Status Bad(const std::string& option, const std::string& why) {
  return Status::Error(option + ": " + why);
}

}  // namespace

const char* ImageDatasetToolUsage() { return kUsage; }

Status ParseImageDatasetToolArgs(const std::vector<std::string>& args,
                                 ImageDatasetToolOptions* options) {
  *options = ImageDatasetToolOptions();
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& key = args[i];
    if (key == "--help" || key == "-h") {
      options->help = true;
      return Status::Ok();
    }
    if (key == "--snapshots") return Bad(key, "unknown argument (the image dataset has none)");
    if (key != "--every") {
      rest.push_back(key);
      continue;
    }
    if (i + 1 >= args.size()) return Bad(key, "needs a value");
    const std::string& value = args[++i];
    if (value.empty() || value.size() > 9 ||
        value.find_first_not_of("0123456789") != std::string::npos || std::stoi(value) < 1) {
      return Bad(key, "expected a positive integer, got '" + value + "'");
    }
    options->config.every = std::stoi(value);
  }
  DatasetToolOptions dataset;
  if (Status s = ParseDatasetToolArgs(rest, &dataset); !s.ok()) return s;
  if (dataset.help) {
    options->help = true;
    return Status::Ok();
  }
  options->config.dataset = dataset.config;
  options->seeds = dataset.seeds;
  if (Status s = options->config.validate(); !s.ok()) return Bad("--every", s.message());
  return Status::Ok();
}

}  // namespace asu::semantic
