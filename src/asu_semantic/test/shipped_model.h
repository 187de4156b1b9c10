// The shipped network for the core tests: its path and a loaded, shareable model.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "asu_semantic/semantic_model.h"

namespace asu::semantic::test {

inline const std::string kShippedModelPath =
    std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_v1.onnx";

// The shipped model with max_batch_blocks blocks per forward call; a load error fails the test.
inline std::shared_ptr<SemanticModel> LoadShippedModel(
    int max_batch_blocks = SemanticModelConfig().max_batch_blocks) {
  SemanticModelConfig config;
  config.path = kShippedModelPath;
  config.max_batch_blocks = max_batch_blocks;
  std::unique_ptr<SemanticModel> model;
  const Status s = SemanticModel::Load(config, &model);
  EXPECT_TRUE(s.ok()) << s.message();
  return std::shared_ptr<SemanticModel>(std::move(model));
}

}  // namespace asu::semantic::test
