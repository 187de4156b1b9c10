// Loading the network: the shipped model loads; missing, truncated and garbage files and models
// that disagree with the class catalog are refused with the path in the message.
#include "asu_semantic/semantic_model.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "shipped_model.h"

namespace asu::semantic {
namespace {

const std::string kFixtures = std::string(ASU_SEMANTIC_TEST_DIR) + "/fixtures";
using test::kShippedModelPath;

TEST(SemanticModel, ShippedModelLoadsAndRejectsBadFiles) {
  ASSERT_NE(test::LoadShippedModel(), nullptr);
  std::unique_ptr<SemanticModel> model;
  SemanticModelConfig config;
  config.path = "/nonexistent/semnet.onnx";
  Status s = SemanticModel::Load(config, &model);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/semnet.onnx"), std::string::npos) << s.message();
  // A truncated copy of the shipped model.
  std::ifstream in(kShippedModelPath, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4000u);
  const std::string truncated = ::testing::TempDir() + "/truncated.onnx";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  config.path = truncated;
  s = SemanticModel::Load(config, &model);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(truncated), std::string::npos) << s.message();
  const std::string garbage = ::testing::TempDir() + "/garbage.onnx";
  std::ofstream(garbage) << "this is not a network";
  config.path = garbage;
  EXPECT_FALSE(SemanticModel::Load(config, &model).ok());
  EXPECT_EQ(model, nullptr);
}

// The transfer experiment's model (MODEL_CARD.md), selectable by ~model_path, loads as well.
TEST(SemanticModel, TransferModelLoads) {
  std::unique_ptr<SemanticModel> model;
  SemanticModelConfig config;
  config.path = std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_transfer.onnx";
  const Status s = SemanticModel::Load(config, &model);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_NE(model, nullptr);
}

TEST(SemanticModel, RefusesModelsThatDisagreeWithTheCatalog) {
  std::unique_ptr<SemanticModel> model;
  SemanticModelConfig config;
  config.path = kFixtures + "/semnet_5_channels.onnx";
  Status s = SemanticModel::Load(config, &model);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("6-channel"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(config.path), std::string::npos) << s.message();
  config.path = kFixtures + "/semnet_12_classes.onnx";
  s = SemanticModel::Load(config, &model);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("17 classes"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(config.path), std::string::npos) << s.message();
  EXPECT_EQ(model, nullptr);
}

}  // namespace
}  // namespace asu::semantic
