#include "asu_eval/dataset_options.h"

#include <cerrno>
#include <cstdlib>

namespace asu::semantic {

namespace {

constexpr char kUsage[] =
    "usage: asu_semantic_dataset --seeds A-B[,C-D,E,...] --split NAME --out DIR\n"
    "                            [--frames 900] [--snapshots F1,F2,...]\n"
    "                            [--area-min-m2 60] [--area-max-m2 250] [--step-m 0.1]\n"
    "                            [--clearance-m 0.15] [--sensor kinect_v1]\n"
    "                            [--pose-error-m 0.02] [--pose-error-deg 0.5]\n"
    "                            [--camera-motion survey|handheld]\n"
    "                            [--house-style varied] [--model-library DIR\n"
    "                            [--library-models G,...] [--library-exclude G,...]\n"
    "                            [--library-fraction 0.5]]\n"
    "  Writes DIR/NAME/s<seed>_f<F>/{blocks,tsdf,rgb,target,instance}.npy + meta.json for\n"
    "  every seed (ranges inclusive) and snapshot frame count F (ascending, <= frames; default\n"
    "  frames/6, frames/3, 2*frames/3, frames, i.e. 150,300,600,900). The target floor area of\n"
    "  a seed's house is drawn from the seed, uniform in [area-min-m2, area-max-m2]. Snapshots\n"
    "  whose meta.json exists are skipped (one made with other settings is an error). --step-m\n"
    "  and --clearance-m set the survey trajectory (distance between frames; margin kept from\n"
    "  obstacles beyond the robot radius, small enough for the survey to pass doorways).\n"
    "  --sensor: the depth sensor: kinect_v1 (axial noise k z^2, 1/8 px disparity steps, missing\n"
    "  returns at edges, in the projector's shadow, on glancing and dark surfaces), kinect (the\n"
    "  axial noise only), gaussian (sigma 0.03 m, the data of earlier models) or none.\n"
    "  --pose-error-m S / --pose-error-deg S: the drifting localisation error of the poses fusion\n"
    "  is given (frames are rendered at the true pose): sigma S of x and y (z: S/4), sigma S of\n"
    "  yaw (roll, pitch: 0.3 S); 0 and 0 fuse at the true pose.\n"
    "  --camera-motion: survey (the robot's level camera, default) or handheld (the same path,\n"
    "  the camera looking down 20 deg on average (-10..45), its height varying by -0.5..+0.45 m,\n"
    "  a little roll: the views of a person's recording, walls often seen without their top).\n"
    "  --house-style: classic (the benchmark houses) or varied (wider colours, textures, room\n"
    "  shapes and furniture proportions). --model-library DIR: Gazebo model folders (e.g.\n"
    "  ../shared/models/pal_furniture) swapped in for --library-fraction of the furniture\n"
    "  pieces of their classes; --library-models / --library-exclude: folder name globs to use\n"
    "  only / to leave out (e.g. the held-out models of training/splits.json).\n"
    "  Exit 0 ok, 1 a seed failed, 2 bad arguments.\n";

bool ParseUint(const std::string& text, unsigned long long max, unsigned long long* value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  *value = std::strtoull(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0' && *value <= max;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

// "A-B,C,D-E" -> the seeds in order; false on a malformed item or a reversed range.
bool ParseSeeds(const std::string& text, std::vector<std::uint32_t>* seeds) {
  for (const std::string& item : SplitComma(text)) {
    const std::size_t dash = item.find('-');
    unsigned long long a = 0, b = 0;
    if (!ParseUint(item.substr(0, dash), 0xffffffffull, &a)) return false;
    b = a;
    if (dash != std::string::npos && !ParseUint(item.substr(dash + 1), 0xffffffffull, &b)) {
      return false;
    }
    if (b < a || b - a > 10000000ull) return false;
    for (unsigned long long s = a; s <= b; ++s) seeds->push_back(static_cast<std::uint32_t>(s));
  }
  return !seeds->empty();
}

bool ParseFrameList(const std::string& text, std::vector<int>* frames) {
  for (const std::string& item : SplitComma(text)) {
    unsigned long long f = 0;
    if (!ParseUint(item, 100000000ull, &f)) return false;
    frames->push_back(static_cast<int>(f));
  }
  return true;
}

// The option that sets a DatasetExportConfig field (validate() names the field).
std::string OptionOfField(const std::string& field) {
  if (field == "out_dir") return "--out";
  if (field == "snapshot_frames") return "--snapshots";
  if (field == "survey_clearance_m") return "--clearance-m";
  if (field == "noise") return "--sensor";
  if (field == "pose_error") return "--pose-error-m/--pose-error-deg";
  if (field == "model_library_dir") return "--model-library";
  if (field == "library_include") return "--library-models";
  std::string option = "--" + field;
  for (char& c : option) c = c == '_' ? '-' : c;
  return option;
}

std::vector<int> DefaultSnapshots(int frames) {
  std::vector<int> snapshots;
  for (int f : {frames / 6, frames / 3, 2 * frames / 3, frames}) {
    if (f >= 1 && (snapshots.empty() || f > snapshots.back())) snapshots.push_back(f);
  }
  return snapshots;
}

Status Bad(const std::string& option, const std::string& why) {
  return Status::Error(option + ": " + why);
}

}  // namespace

const char* DatasetToolUsage() { return kUsage; }

Status ParseDatasetToolArgs(const std::vector<std::string>& args, DatasetToolOptions* options) {
  *options = DatasetToolOptions();
  DatasetExportConfig& config = options->config;
  bool have_snapshots = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& key = args[i];
    if (key == "--help" || key == "-h") {
      options->help = true;
      return Status::Ok();
    }
    if (i + 1 >= args.size())
      return Bad(key, key.rfind("--", 0) == 0 ? "needs a value" : "unknown argument");
    const std::string& value = args[++i];
    const std::string not_a_number = "expected a number, got '" + value + "'";
    unsigned long long n = 0;
    double x = 0.0;
    if (key == "--seeds") {
      if (!ParseSeeds(value, &options->seeds))
        return Bad(key, "expected A-B[,C-D,E,...], got '" + value + "'");
    } else if (key == "--split") {
      config.split = value;
    } else if (key == "--out") {
      config.out_dir = value;
    } else if (key == "--frames") {
      if (!ParseUint(value, 100000000ull, &n) || n < 1)
        return Bad(key, "expected a positive integer, got '" + value + "'");
      config.frames = static_cast<int>(n);
    } else if (key == "--snapshots") {
      config.snapshot_frames.clear();
      if (!ParseFrameList(value, &config.snapshot_frames))
        return Bad(key, "expected F1,F2,..., got '" + value + "'");
      have_snapshots = true;
    } else if (key == "--area-min-m2") {
      if (!ParseDouble(value, &config.area_min_m2)) return Bad(key, not_a_number);
    } else if (key == "--area-max-m2") {
      if (!ParseDouble(value, &config.area_max_m2)) return Bad(key, not_a_number);
    } else if (key == "--step-m") {
      if (!ParseDouble(value, &config.step_m)) return Bad(key, not_a_number);
    } else if (key == "--clearance-m") {
      if (!ParseDouble(value, &config.survey_clearance_m)) return Bad(key, not_a_number);
    } else if (key == "--sensor") {
      if (!sim::DepthNoiseModelFromName(value, &config.noise.model))
        return Bad(key, "expected kinect_v1, kinect, gaussian or none, got '" + value + "'");
    } else if (key == "--pose-error-m") {
      if (!ParseDouble(value, &x)) return Bad(key, not_a_number);
      config.pose_error.translation_sigma_m = x;
      config.pose_error.vertical_sigma_m = 0.25 * x;
    } else if (key == "--pose-error-deg") {
      if (!ParseDouble(value, &x)) return Bad(key, not_a_number);
      config.pose_error.yaw_sigma_deg = x;
      config.pose_error.roll_pitch_sigma_deg = 0.3 * x;
    } else if (key == "--camera-motion") {
      if (value != "survey" && value != "handheld")
        return Bad(key, "expected survey or handheld, got '" + value + "'");
      config.camera_motion.handheld = value == "handheld";
    } else if (key == "--house-style") {
      if (!sim::HouseStyleFromName(value, &config.house_style))
        return Bad(key, "expected classic or varied, got '" + value + "'");
    } else if (key == "--model-library") {
      config.model_library_dir = value;
    } else if (key == "--library-models") {
      config.library_include = SplitComma(value);
    } else if (key == "--library-exclude") {
      config.library_exclude = SplitComma(value);
    } else if (key == "--library-fraction") {
      if (!ParseDouble(value, &config.library_fraction)) return Bad(key, not_a_number);
    } else {
      return Bad(key, "unknown argument");
    }
  }
  if (options->seeds.empty()) return Bad("--seeds", "required");
  if (config.out_dir.empty()) return Bad("--out", "required");
  if (config.split.empty()) return Bad("--split", "required");
  if (!have_snapshots) config.snapshot_frames = DefaultSnapshots(config.frames);
  if (Status s = config.validate(); !s.ok()) {
    return Bad(OptionOfField(s.message().substr(0, s.message().find(':'))), s.message());
  }
  return Status::Ok();
}

}  // namespace asu::semantic
