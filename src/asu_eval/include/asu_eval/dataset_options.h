// The command line of asu_semantic_dataset (tools/dataset.cpp), parsed apart from main so that
// it is tested: which seeds, and the DatasetExportConfig.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_eval/dataset_export.h"

namespace asu::semantic {

struct DatasetToolOptions {
  DatasetExportConfig config;
  std::vector<std::uint32_t> seeds;
  bool help = false;  // --help / -h: print DatasetToolUsage(), nothing else parsed
};

const char* DatasetToolUsage();

// Parses the arguments after the program name into *options (defaults first). The error message
// starts with the option it is about ("--seeds: required"); the config passes validate().
Status ParseDatasetToolArgs(const std::vector<std::string>& args, DatasetToolOptions* options);

}  // namespace asu::semantic
