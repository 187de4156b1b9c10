// The 2-D image model: the fixture loads and reproduces torch (layout, softmax); missing, corrupt
// and wrong-shaped models are refused naming the path; any 4:3 size is taken, others refused.
#include "asu_semantic/image_model.h"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"

namespace asu::semantic {
namespace {

const std::string kFixtures = std::string(ASU_SEMANTIC_TEST_DIR) + "/fixtures";
const std::string kFixture = kFixtures + "/image_17_classes.onnx";

std::unique_ptr<ImageModel> LoadFixture() {
  std::unique_ptr<ImageModel> model;
  ImageModelConfig config;
  config.path = kFixture;
  const Status s = ImageModel::Load(config, &model);
  EXPECT_TRUE(s.ok()) << s.message();
  return model;
}

// training/make_image_test_fixtures.py: synthetic_rgb().
std::vector<std::uint8_t> SyntheticRgb() {
  std::vector<std::uint8_t> rgb(3 * kImageCells);
  for (int y = 0; y < kImageHeightPx; ++y)
    for (int x = 0; x < kImageWidthPx; ++x) {
      std::uint8_t* p = &rgb[3 * (x + kImageWidthPx * y)];
      p[0] = static_cast<std::uint8_t>((3 * x + y) % 256);
      p[1] = static_cast<std::uint8_t>((x * y) % 256);
      p[2] = static_cast<std::uint8_t>(255 - x);
    }
  return rgb;
}

TEST(ImageModel, ReproducesTorchOnTheFixture) {
  auto model = LoadFixture();
  ASSERT_NE(model, nullptr);
  const std::vector<std::uint8_t> rgb = SyntheticRgb();
  std::vector<float> prob;
  const Status s = model->infer(rgb.data(), kImageWidthPx, kImageHeightPx, &prob);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(prob.size(), static_cast<std::size_t>(kImageCells) * kNumClasses);
  for (int c = 0; c < kImageCells; c += 997) {
    double sum = 0.0;
    for (int k = 0; k < kNumClasses; ++k) sum += prob[c * kNumClasses + k];
    EXPECT_NEAR(sum, 1.0, 1e-5);
  }
  std::ifstream ref(kFixtures + "/image_17_classes.reference.txt");
  ASSERT_TRUE(ref.good());
  std::string line;
  int pixels = 0;
  while (std::getline(ref, line)) {
    std::istringstream in(line);
    int x = 0, y = 0;
    in >> x >> y;
    for (int k = 0; k < kNumClasses; ++k) {
      double p = 0.0;
      in >> p;
      EXPECT_NEAR(prob[(x + kImageWidthPx * y) * kNumClasses + k], p, 1e-5)
          << "pixel " << x << "," << y << " class " << k;
    }
    ++pixels;
  }
  EXPECT_EQ(pixels, 6);
  EXPECT_EQ(model->forwardCalls(), 1);
}

TEST(ImageModel, DownsamplesAnyFourToThreeImageByAreaMeans) {
  auto model = LoadFixture();
  ASSERT_NE(model, nullptr);
  // A 640 x 480 image whose 4 x 4 blocks all equal the synthetic image's pixel: the area
  // downsampling gives the 160 x 120 image back, so the output equals it.
  const std::vector<std::uint8_t> small = SyntheticRgb();
  std::vector<std::uint8_t> big(3 * 640 * 480);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x)
      for (int c = 0; c < 3; ++c)
        big[3 * (x + 640 * y) + c] = small[3 * (x / 4 + kImageWidthPx * (y / 4)) + c];
  std::vector<float> a, b;
  ASSERT_TRUE(model->infer(small.data(), kImageWidthPx, kImageHeightPx, &a).ok());
  ASSERT_TRUE(model->infer(big.data(), 640, 480, &b).ok());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-6) << i;
  std::vector<std::uint8_t> other(3 * 320 * 240, 128);
  EXPECT_TRUE(model->infer(other.data(), 320, 240, &b).ok());
  const Status wide = model->infer(big.data(), 640, 360, &b);
  EXPECT_FALSE(wide.ok());
  EXPECT_NE(wide.message().find("640x360"), std::string::npos) << wide.message();
  EXPECT_FALSE(model->infer(big.data(), 80, 60, &b).ok());
}

// The fixture of the image training pipeline (training/train_image.py) has the same contract.
TEST(ImageModel, TheTrainingPipelinesFixtureLoads) {
  std::unique_ptr<ImageModel> model;
  ImageModelConfig config;
  config.path = std::string(ASU_SEMANTIC_MODEL_DIR) + "/image_test_fixture.onnx";
  const Status s = ImageModel::Load(config, &model);
  ASSERT_TRUE(s.ok()) << s.message();
  std::vector<std::uint8_t> rgb(3 * 640 * 480, 90);
  std::vector<float> prob;
  ASSERT_TRUE(model->infer(rgb.data(), 640, 480, &prob).ok());
  EXPECT_EQ(prob.size(), static_cast<std::size_t>(kImageCells) * kNumClasses);
}

void ExpectRefused(const std::string& path, const std::string& what) {
  std::unique_ptr<ImageModel> model;
  ImageModelConfig config;
  config.path = path;
  const Status s = ImageModel::Load(config, &model);
  ASSERT_FALSE(s.ok()) << path;
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(what), std::string::npos) << s.message();
  EXPECT_EQ(model, nullptr);
}

TEST(ImageModel, RefusesMissingCorruptAndWrongShapedModels) {
  ExpectRefused("/nonexistent/image.onnx", "cannot open");
  const std::string garbage = ::testing::TempDir() + "/image_garbage.onnx";
  std::ofstream(garbage) << "this is not a network";
  ExpectRefused(garbage, "image model");
  std::ifstream in(kFixture, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = ::testing::TempDir() + "/image_truncated.onnx";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  ExpectRefused(truncated, "image model");
  ExpectRefused(kFixtures + "/image_12_classes.onnx", "1x12x120x160");
  ExpectRefused(kFixtures + "/image_half_resolution.onnx", "1x17x60x80");
  ExpectRefused(kFixtures + "/image_4_channels.onnx", "image model");
  // The 3-D network is not an image model.
  ExpectRefused(std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_v1.onnx", "image model");
  ImageModelConfig config;
  EXPECT_FALSE(config.validate().ok());
  config.path = kFixture;
  config.num_threads = -1;
  EXPECT_NE(config.validate().message().find("num_threads"), std::string::npos);
}

}  // namespace
}  // namespace asu::semantic
