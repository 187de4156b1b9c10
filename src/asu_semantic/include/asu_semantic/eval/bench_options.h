// Command line of asu_semantic_bench (tools/bench.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::semantic {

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
  std::string bookstore_path;        // "none" = skip
  int bookstore_frames = 1500;       // survey length in the bookstore (as the houses)
  bool help = false;
};

extern const char kBenchUsage[];

// "A-B[,C-D,E,...]" (inclusive ranges) -> the seeds in order; false when malformed.
bool ParseSeedList(const std::string& text, std::vector<std::uint32_t>* seeds);

// Parses argv over the defaults already in *options. Errors name the option.
Status ParseBenchOptions(int argc, const char* const* argv, BenchOptions* options);

// The "test" seeds of a splits.json file ({"test": {"seeds": "3000-3009"}, ...}).
Status ReadTestSeeds(const std::string& splits_path, std::vector<std::uint32_t>* seeds);

}  // namespace asu::semantic
