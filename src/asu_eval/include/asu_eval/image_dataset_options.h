// The command line of asu_semantic_image_dataset (tools/image_dataset.cpp): the options of
// asu_semantic_dataset (dataset_options.h: seeds, split, out, houses, library, sensor, survey)
// without --snapshots, plus --every K.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_eval/image_dataset_export.h"

namespace asu::semantic {

struct ImageDatasetToolOptions {
  ImageDatasetConfig config;
  std::vector<std::uint32_t> seeds;
  bool help = false;  // --help / -h: print ImageDatasetToolUsage(), nothing else parsed
};

const char* ImageDatasetToolUsage();

// Parses the arguments after the program name (defaults first). Errors start with the option
// ("--every: expected a positive integer, got 'x'"); the config passes validate().
Status ParseImageDatasetToolArgs(const std::vector<std::string>& args,
                                 ImageDatasetToolOptions* options);

}  // namespace asu::semantic
