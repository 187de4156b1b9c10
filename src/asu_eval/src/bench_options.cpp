#include "asu_eval/bench_options.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace asu::semantic {

const char kImageOracle[] = "oracle";

const char kBenchUsage[] =
    "usage: asu_semantic_bench [--seeds A-B[,C,...]] [--frames 1500] [--update-every 15]\n"
    "                          [--model FILE.onnx] [--threads 2] [--window-pairs 2]\n"
    "                          [--relabel-min-change 0 (the online map's change gate)]\n"
    "                          [--json FILE] [--dump-cubes DIR]\n"
    "                          [--bookstore FILE.world|none] [--world FILE.world|FILE.yaml]...\n"
    "                          [--world-frames 1500 (alias --bookstore-frames)]\n"
    "                          [--sensor gaussian|kinect_v1|kinect|none (every survey's depth)]\n"
    "                          [--model-library DIR --heldout-models NAME,NAME,...]\n"
    "                          [--image-model FILE.onnx|oracle [--image-every 5]\n"
    "                           [--image-weights 0,0.5,1,2] [--image-pooling mean|max]]\n"
    "  --world may be repeated: each world is surveyed, labelled once and scored (JSON\n"
    "  \"worlds\", keyed by the file's base name). --model-library/--heldout-models: the test\n"
    "  houses again, furnished from the library restricted to those models (the held-out-model\n"
    "  split). --image-model: the 2-D path of issue #19 (every --image-every-th frame through\n"
    "  the image network, pooled into the voxels, combined with the 3-D labels per weight; JSON\n"
    "  \"image_fusion\" beside the 3-D figures, which it leaves unchanged); oracle: the\n"
    "  renderer's ground-truth class image instead of a network (the path's upper bound).\n"
    "  Seeds default to the \"test\" split of training/splits.json. Exit 0 ok, 1 a run failed,\n"
    "  2 bad arguments.\n";

namespace {

bool ParseUint(const std::string& text, unsigned long long max, unsigned long long* value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  *value = std::strtoull(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0' && *value <= max;
}

Status ParseInt(const std::string& key, const std::string& value, int min, int* out) {
  unsigned long long n = 0;
  if (!ParseUint(value, 1000000000ull, &n) || static_cast<long long>(n) < min) {
    return Status::Error(key + ": expected an integer >= " + std::to_string(min) + ", got '" +
                         value + "'");
  }
  *out = static_cast<int>(n);
  return Status::Ok();
}

Status ParseFraction(const std::string& key, const std::string& value, double* out) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || errno != 0 || *end != '\0' || !(x >= 0.0 && x < 1.0)) {
    return Status::Error(key + ": expected a number in [0, 1), got '" + value + "'");
  }
  *out = x;
  return Status::Ok();
}

// "a,b,c" -> {a, b, c}; empty items are an error.
Status ParseNameList(const std::string& key, const std::string& value,
                     std::vector<std::string>* out) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = value.find(',', start);
    const std::string item = value.substr(start, comma - start);
    if (item.empty()) return Status::Error(key + ": empty name in '" + value + "'");
    names.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  *out = names;
  return Status::Ok();
}

// "a,b,c" -> finite numbers >= 0 (at least one).
Status ParseWeightList(const std::string& key, const std::string& value,
                       std::vector<double>* out) {
  std::vector<std::string> items;
  if (Status s = ParseNameList(key, value, &items); !s.ok()) return s;
  std::vector<double> weights;
  for (const std::string& item : items) {
    errno = 0;
    char* end = nullptr;
    const double w = std::strtod(item.c_str(), &end);
    if (errno != 0 || *end != '\0' || !(w >= 0.0 && w <= 1e6)) {
      return Status::Error(key + ": expected numbers >= 0, got '" + item + "' in '" + value + "'");
    }
    weights.push_back(w);
  }
  *out = weights;
  return Status::Ok();
}

}  // namespace

std::string WorldKey(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

Status BenchWorlds(const BenchOptions& options, std::vector<BenchWorld>* worlds) {
  namespace fs = std::filesystem;
  std::vector<BenchWorld> out;
  if (!options.bookstore_path.empty() && options.bookstore_path != "none") {
    out.push_back({options.bookstore_path, WorldKey(options.bookstore_path), "bookstore"});
  }
  for (const BenchWorld& w : options.worlds) {
    bool same_file = false;
    for (const BenchWorld& o : out) {
      if (o.key != w.key) continue;
      std::error_code ec;
      same_file = fs::equivalent(o.path, w.path, ec);
      if (!same_file) {
        return Status::Error("--world " + w.path + ": another world (" + o.path +
                             ") has the same file name " + w.key);
      }
    }
    if (!same_file) out.push_back(w);
  }
  *worlds = out;
  return Status::Ok();
}

bool ParseSeedList(const std::string& text, std::vector<std::uint32_t>* seeds) {
  std::vector<std::uint32_t> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    const std::size_t dash = item.find('-');
    unsigned long long a = 0, b = 0;
    if (!ParseUint(item.substr(0, dash), 0xffffffffull, &a)) return false;
    b = a;
    if (dash != std::string::npos && !ParseUint(item.substr(dash + 1), 0xffffffffull, &b)) {
      return false;
    }
    if (b < a || b - a > 1000000ull) return false;
    for (unsigned long long s = a; s <= b; ++s) out.push_back(static_cast<std::uint32_t>(s));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  *seeds = out;
  return true;
}

Status ParseBenchOptions(int argc, const char* const* argv, BenchOptions* o) {
  std::string image_option;  // an --image-* option other than --image-model, if any
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--help" || key == "-h") {
      o->help = true;
      return Status::Ok();
    }
    if (key.rfind("--", 0) != 0) return Status::Error(key + ": unknown argument");
    if (i + 1 >= argc) return Status::Error(key + ": needs a value");
    const std::string value = argv[++i];
    Status s = Status::Ok();
    if (key == "--seeds") {
      if (!ParseSeedList(value, &o->seeds)) {
        s = Status::Error(key + ": expected A-B[,C-D,E,...], got '" + value + "'");
      }
    } else if (key == "--frames") {
      s = ParseInt(key, value, 1, &o->frames);
    } else if (key == "--update-every") {
      s = ParseInt(key, value, 1, &o->update_every);
    } else if (key == "--threads") {
      s = ParseInt(key, value, 1, &o->threads);
    } else if (key == "--relabel-min-change") {
      s = ParseFraction(key, value, &o->relabel_min_input_change);
    } else if (key == "--window-pairs") {
      s = ParseInt(key, value, 0, &o->window_pairs);
    } else if (key == "--sensor") {
      if (!sim::DepthNoiseModelFromName(value, &o->sensor.model)) {
        s = Status::Error("--sensor: '" + value + "': expected none, gaussian, kinect or kinect_v1");
      }
    } else if (key == "--world-frames" || key == "--bookstore-frames") {
      s = ParseInt(key, value, 1, &o->world_frames);
    } else if (key == "--model") {
      o->model_path = value;
    } else if (key == "--json") {
      o->json_path = value;
    } else if (key == "--dump-cubes") {
      o->dump_dir = value;
    } else if (key == "--bookstore") {
      o->bookstore_path = value;
    } else if (key == "--world") {
      std::error_code ec;
      const std::string ext = std::filesystem::path(value).extension().string();
      if (!std::filesystem::is_regular_file(value, ec)) {
        s = Status::Error(key + " " + value + ": no such file");
      } else if (ext != ".world" && ext != ".sdf" && ext != ".yaml" && ext != ".yml") {
        s = Status::Error(key + " " + value + ": expected a .world, .sdf, .yaml or .yml file");
      } else {
        o->worlds.push_back({value, WorldKey(value), ""});
      }
    } else if (key == "--model-library") {
      std::error_code ec;
      if (!std::filesystem::is_directory(value, ec)) {
        s = Status::Error(key + " " + value + ": no such folder");
      } else {
        o->model_library_dir = value;
      }
    } else if (key == "--heldout-models") {
      s = ParseNameList(key, value, &o->heldout_models);
    } else if (key == "--image-model") {
      std::error_code ec;
      if (value != kImageOracle && !std::filesystem::is_regular_file(value, ec)) {
        s = Status::Error(key + " " + value + ": no such file");
      } else {
        o->image_model_path = value;
      }
    } else if (key == "--image-every") {
      s = ParseInt(key, value, 1, &o->image_every);
      image_option = key;
    } else if (key == "--image-weights") {
      s = ParseWeightList(key, value, &o->image_weights);
      image_option = key;
    } else if (key == "--image-pooling") {
      if (value != "mean" && value != "max") {
        s = Status::Error(key + ": expected mean or max, got '" + value + "'");
      }
      o->image_pooling_max = value == "max";
      image_option = key;
    } else {
      s = Status::Error(key + ": unknown option");
    }
    if (!s.ok()) return s;
  }
  if (!image_option.empty() && o->image_model_path.empty()) {
    return Status::Error(image_option + ": needs --image-model FILE.onnx");
  }
  if (o->model_library_dir.empty() != o->heldout_models.empty()) {
    return Status::Error(o->model_library_dir.empty()
                             ? "--heldout-models: needs --model-library DIR"
                             : "--model-library: needs --heldout-models NAME,NAME,...");
  }
  for (std::size_t i = 0; i < o->worlds.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (o->worlds[k].key == o->worlds[i].key) {
        return Status::Error("--world " + o->worlds[i].path + ": given twice, or another world (" +
                             o->worlds[k].path + ") has the same file name");
      }
    }
  }
  return Status::Ok();
}

Status ReadTestSeeds(const std::string& splits_path, std::vector<std::uint32_t>* seeds) {
  std::ifstream in(splits_path);
  if (!in) return Status::Error(splits_path + ": cannot open (pass --seeds)");
  try {
    nlohmann::json j;
    in >> j;
    const std::string text = j.at("test").at("seeds").get<std::string>();
    if (!ParseSeedList(text, seeds)) {
      return Status::Error(splits_path + ": test.seeds '" + text + "' is not A-B[,C,...]");
    }
  } catch (const std::exception& e) {
    return Status::Error(splits_path + ": no test.seeds string (" + e.what() + ")");
  }
  return Status::Ok();
}

}  // namespace asu::semantic
