// Command line of asu_semantic_bench (tools/bench.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/depth_noise.h"

namespace asu::semantic {

// A foreign world of the benchmark: a Gazebo world or scene file, surveyed and scored.
struct BenchWorld {
  std::string path;
  std::string key;    // its entry in the JSON "worlds" object: the file's base name
  std::string alias;  // "bookstore" for --bookstore (also gives the bookstore_* keys), else empty
};

struct BenchOptions {
  std::vector<std::uint32_t> seeds;  // empty = the "test" seeds of training/splits.json
  int frames = 1500;                 // survey length per house (as in training)
  int update_every = 15;  // fused frames per online update: the node's 0.5 s period at 30 Hz
  int threads = 2;                   // OpenCV threads of the online and incremental parts
  double relabel_min_input_change = 0.0;  // the online map's change gate (semantic_map.h)
  int window_pairs = 2;              // incremental/full window pairs per house and overlap
  std::string model_path;            // the .onnx
  std::string json_path;             // empty = no JSON
  std::string dump_dir;              // empty = no cubes for the peer
  std::string bookstore_path;        // "none" = skip; a missing file is reported, not an error
  int world_frames = 1500;           // survey length in each world (as the houses)
  // The depth sensor of every survey (--sensor): the Gaussian noise of the earlier benchmarks by
  // default, or kinect_v1 (the training surveys' sensor: disparity steps, missing returns).
  sim::DepthNoiseConfig sensor;
  std::vector<BenchWorld> worlds;    // --world FILE, in order (each file must exist)
  // Held-out-model split: the test houses furnished with these models of the library only.
  std::string model_library_dir;            // empty = no held-out-model split
  std::vector<std::string> heldout_models;  // model folder names (--heldout-models a,b,c)
  // The image path (bench_image_fusion.h, issue #19): the 2-D model, run on every
  // image_every-th survey frame of every scene, pooled, combined with each weight at read time.
  std::string image_model_path;  // empty = no image path; kImageOracle = ground-truth images
  int image_every = 5;
  std::vector<double> image_weights = {0.0, 0.5, 1.0, 2.0};
  bool image_pooling_max = false;                     // --image-pooling max (default mean)
  bool help = false;
};

extern const char kBenchUsage[];
// --image-model oracle: the renderer's class image as the 2-D probabilities (an upper bound of
// the image path; evaluation only).
extern const char kImageOracle[];

// The JSON key of a world file: its base name ("bookstore.world").
std::string WorldKey(const std::string& path);

// The worlds to run: the bookstore (unless "none"; kept even when its file is missing, so that the
// run reports it skipped) followed by options.worlds; a --world naming the bookstore's file again
// is dropped. Error when two different files share a base name (they would share a JSON key).
Status BenchWorlds(const BenchOptions& options, std::vector<BenchWorld>* worlds);

// "A-B[,C-D,E,...]" (inclusive ranges) -> the seeds in order; false when malformed.
bool ParseSeedList(const std::string& text, std::vector<std::uint32_t>* seeds);

// Parses argv over the defaults already in *options. Errors name the option (and, for --world and
// --model-library, the missing file); --world may be given any number of times, two worlds with
// the same base name are an error; --model-library and --heldout-models go together;
// --image-every, --image-weights and --image-pooling need --image-model.
Status ParseBenchOptions(int argc, const char* const* argv, BenchOptions* options);

// The "test" seeds of a splits.json file ({"test": {"seeds": "3000-3009"}, ...}).
Status ReadTestSeeds(const std::string& splits_path, std::vector<std::uint32_t>* seeds);

}  // namespace asu::semantic
