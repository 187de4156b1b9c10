#include "asu_eval/image_dataset_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_eval/image_dataset_options.h"

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

sim::RenderedFrame Frame(int w, int h) {
  sim::RenderedFrame f;
  f.width_px = w;
  f.height_px = h;
  f.rgb.assign(3 * w * h, 0);
  f.depth_m.assign(w * h, 1.0f);
  f.class_id.assign(w * h, 0);
  f.instance_id.assign(w * h, 0);
  return f;
}

TEST(ImageDatasetExportTest, DownsampleTakesTheAreaMeanAndTheModeOfEachCell) {
  sim::RenderedFrame f = Frame(8, 4);
  // Left cell: 9 pixels wall, 7 chair -> wall; right cell: 8 chair, 8 nothing -> the lower id (0).
  for (int v = 0; v < 4; ++v) {
    for (int u = 0; u < 8; ++u) {
      const int i = v * 8 + u;
      if (u < 4) f.class_id[i] = (v * 4 + u) < 9 ? 1 : 6;
      else f.class_id[i] = v < 2 ? 6 : 0;
      f.rgb[3 * i] = static_cast<std::uint8_t>(u < 4 ? 100 : (v < 2 ? 200 : 0));  // R
      f.rgb[3 * i + 1] = 40;                                                        // G
      f.rgb[3 * i + 2] = static_cast<std::uint8_t>(u * 10);                         // B
    }
  }
  std::vector<std::uint8_t> rgb, label;
  const Status s = DownsampleFrame(f, 4, &rgb, &label);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(label.size(), 2u);
  ASSERT_EQ(rgb.size(), 6u);
  EXPECT_EQ(label[0], 1);
  EXPECT_EQ(label[1], 0);
  EXPECT_EQ(rgb[0], 100);
  EXPECT_EQ(rgb[1], 40);
  EXPECT_EQ(rgb[2], 15);  // mean of 0, 10, 20, 30
  EXPECT_EQ(rgb[3], 100);
  EXPECT_EQ(rgb[5], 55);  // mean of 40, 50, 60, 70
}

TEST(ImageDatasetExportTest, DownsampleRefusesBadSizesAndClassIds) {
  std::vector<std::uint8_t> rgb, label;
  EXPECT_FALSE(DownsampleFrame(Frame(6, 4), 4, &rgb, &label).ok());
  sim::RenderedFrame f = Frame(4, 4);
  f.class_id[5] = kNumClasses;
  EXPECT_FALSE(DownsampleFrame(f, 4, &rgb, &label).ok());
}

TEST(ImageDatasetExportTest, DownsampledCameraCoversTheSamePixels) {
  const PinholeCamera c = DownsampledCamera(PinholeCamera(), 4);
  EXPECT_EQ(c.width_px, 160);
  EXPECT_EQ(c.height_px, 120);
  EXPECT_DOUBLE_EQ(c.fx_px, 525.0 / 4);
  EXPECT_DOUBLE_EQ(c.cx_px, 79.5);  // the centre of full pixels 0..639 is that of 0..159
  EXPECT_DOUBLE_EQ(c.cy_px, 59.5);
}

TEST(ImageDatasetExportTest, OptionsTakeTheDatasetToolsPlusEvery) {
  ImageDatasetToolOptions o;
  Status s = ParseImageDatasetToolArgs({"--seeds", "3-4", "--split", "train", "--out", "/tmp/x",
                                        "--every", "7", "--house-style", "classic",
                                        "--frames", "50"},
                                       &o);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(o.config.every, 7);
  EXPECT_EQ(o.config.dataset.frames, 50);
  EXPECT_EQ(o.config.dataset.house_style, sim::HouseStyle::kClassic);
  EXPECT_EQ(o.seeds, (std::vector<std::uint32_t>{3, 4}));
  s = ParseImageDatasetToolArgs({"--seeds", "3", "--split", "t", "--out", "x", "--every", "0"}, &o);
  EXPECT_EQ(s.message().rfind("--every:", 0), 0u) << s.message();
  s = ParseImageDatasetToolArgs({"--seeds", "3", "--split", "t", "--out", "x", "--snapshots", "1"},
                                &o);
  EXPECT_EQ(s.message().rfind("--snapshots:", 0), 0u) << s.message();
  s = ParseImageDatasetToolArgs({"--split", "t", "--out", "x"}, &o);
  EXPECT_EQ(s.message().rfind("--seeds:", 0), 0u) << s.message();
  ASSERT_TRUE(ParseImageDatasetToolArgs({"--help"}, &o).ok());
  EXPECT_TRUE(o.help);
}

TEST(ImageDatasetExportTest, SameSeedGivesByteIdenticalFilesAndResumes) {
  const fs::path root = fs::path(::testing::TempDir()) /
                        ("image_dataset_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  ImageDatasetConfig config;
  config.dataset.split = "unit";
  config.dataset.frames = 40;
  config.dataset.area_min_m2 = 60.0;
  config.dataset.area_max_m2 = 80.0;
  config.every = 10;
  ImageExportSummary a, b;
  config.dataset.out_dir = (root / "a").string();
  Status s = ExportSceneImages(config, 5, &a);
  ASSERT_TRUE(s.ok()) << s.message();
  config.dataset.out_dir = (root / "b").string();
  s = ExportSceneImages(config, 5, &b);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(a.frames_written, 4);
  const fs::path da = root / "a/unit/s5", db = root / "b/unit/s5";
  for (const char* file :
       {"rgb.npy", "label.npy", "frames.npy", "T_map_optical.npy", "meta.json"}) {
    const std::string bytes = ReadAll(da / file);
    EXPECT_FALSE(bytes.empty()) << file;
    EXPECT_TRUE(bytes == ReadAll(db / file)) << file;
  }
  const nlohmann::json meta = nlohmann::json::parse(ReadAll(da / "meta.json"));
  EXPECT_EQ(meta["kind"], "images");
  EXPECT_EQ(meta["every"], 10);
  EXPECT_EQ(meta["num_frames"], 4);
  EXPECT_EQ(meta["camera"]["width_px"], 160);
  std::size_t pixels = 0;
  for (const auto& item : meta["pixels"].items()) pixels += item.value().get<std::size_t>();
  EXPECT_EQ(pixels, 4u * 160 * 120);
  EXPECT_GT(meta["pixels"]["wall"].get<std::size_t>(), 0u);
  // Again: skipped; with another --every: an error, not a silent overwrite.
  s = ExportSceneImages(config, 5, &b);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_TRUE(b.skipped);
  config.every = 5;
  EXPECT_FALSE(ExportSceneImages(config, 5, &b).ok());
  fs::remove_all(root);
}

}  // namespace
}  // namespace asu::semantic
