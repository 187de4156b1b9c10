// Every reader on a small sequence written by the test (known poses and depths), damaged files,
// and the real TUM frame pair from ../shared/data/rgbd_samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "asu_recordings/image_io.h"
#include "asu_recordings/recording_reader.h"
#include "asu_recordings/sequence_writer.h"
#include "synthetic_views.h"
#include "test_dir.h"

namespace asu::recordings {
namespace {

using testing::TempDir;
using testing::WriteText;

std::vector<RgbdFrame> MakeFrames(int n) {
  const std::vector<testing::PlanePatch> scene = {
      {Vector3d::UnitZ(), 0.0},                                            // floor
      {Vector3d::UnitX(), -4.0, Vector3d(4, 0, 1), 10.0, {200, 30, 30}}};  // wall at x = 4
  std::vector<RgbdFrame> frames;
  for (int i = 0; i < n; ++i) {
    const Isometry3d T = testing::LookAlong(Vector3d(0.1 * i, 0.0, 1.2),
                                            Vector3d(1.0, 0.1 * i, -0.4), Vector3d::UnitZ());
    frames.push_back(testing::RenderFrame(scene, testing::SmallCamera(), T, 100.0 + i / 30.0));
  }
  return frames;
}

void WriteSequence(RecordingFormat format, const std::string& dir,
                   const std::vector<RgbdFrame>& frames) {
  SequenceWriter writer;
  ASSERT_TRUE(writer.open(format, dir).ok());
  for (const RgbdFrame& f : frames) ASSERT_TRUE(writer.add(f).ok());
  ASSERT_TRUE(writer.close().ok());
}

// Depth within the layout's quantisation, NaN where nothing was seen, colour exact, pose exact.
void ExpectSameFrame(const RgbdFrame& expected, const RgbdFrame& got, double depth_tol_m) {
  ASSERT_EQ(got.depth_m.size(), expected.depth_m.size());
  ASSERT_EQ(got.depth_m.type(), CV_32FC1);
  ASSERT_EQ(got.rgb.type(), CV_8UC3);
  int mismatches = 0;
  for (int v = 0; v < got.depth_m.rows; ++v) {
    for (int u = 0; u < got.depth_m.cols; ++u) {
      const float e = expected.depth_m.at<float>(v, u), g = got.depth_m.at<float>(v, u);
      if (std::isnan(e) != std::isnan(g) || (!std::isnan(e) && std::abs(e - g) > depth_tol_m))
        ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(cv::norm(got.rgb, expected.rgb, cv::NORM_INF), 0.0);
  ASSERT_TRUE(got.has_pose);
  EXPECT_LT((got.T_world_camera.matrix() - expected.T_world_camera.matrix()).cwiseAbs().maxCoeff(),
            1e-6);
}

class ReaderRoundTrip : public ::testing::TestWithParam<RecordingFormat> {};

TEST_P(ReaderRoundTrip, ReadsBackWhatWasWritten) {
  TempDir dir;
  const std::vector<RgbdFrame> frames = MakeFrames(4);
  WriteSequence(GetParam(), dir.str(), frames);
  RecordingFormat detected;
  ASSERT_TRUE(DetectFormat(dir.str(), &detected).ok());
  EXPECT_EQ(detected, GetParam());
  RecordingConfig config;
  auto reader = MakeReader(GetParam(), config);
  ASSERT_TRUE(reader->open(dir.str()).ok());
  ASSERT_EQ(reader->size(), frames.size());
  const double tol = GetParam() == RecordingFormat::kTum ? 0.5 / 5000.0 + 1e-6 : 0.5e-3 + 1e-6;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    RgbdFrame f;
    ASSERT_TRUE(reader->read(i, &f).ok());
    ExpectSameFrame(frames[i], f, tol);
    if (GetParam() == RecordingFormat::kTum) {
      EXPECT_NEAR(f.stamp_s, frames[i].stamp_s, 1e-6);
    } else {
      EXPECT_NEAR(f.stamp_s, config.first_stamp_s + i / config.frame_rate_hz, 1e-9);
    }
  }
  EXPECT_FALSE(reader->describe().empty());
}

INSTANTIATE_TEST_SUITE_P(Layouts, ReaderRoundTrip,
                         ::testing::Values(RecordingFormat::kTum, RecordingFormat::kRedwood,
                                           RecordingFormat::kSevenScenes));

TEST(TumReader, AssociatesNearestRgbWithinTolerance) {
  TempDir dir;
  const std::vector<RgbdFrame> frames = MakeFrames(3);
  WriteSequence(RecordingFormat::kTum, dir.str(), frames);
  // rgb stamps 15 ms early for frame 0, 41 ms late (too far) for frame 1, exact for frame 2.
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%.6f rgb/%.6f.png\n%.6f rgb/%.6f.png\n%.6f rgb/%.6f.png\n",
                frames[0].stamp_s - 0.015, frames[0].stamp_s, frames[1].stamp_s + 0.041,
                frames[1].stamp_s, frames[2].stamp_s, frames[2].stamp_s);
  WriteText(dir / "rgb.txt", buf);
  RecordingConfig config;
  auto reader = MakeReader(RecordingFormat::kTum, config);
  ASSERT_TRUE(reader->open(dir.str()).ok());
  // Frame 1's depth finds rgb 0 at 48 ms, rgb 2 at 33 ms and rgb 1 at 41 ms: all too far.
  ASSERT_EQ(reader->size(), 2u);
  EXPECT_NEAR(reader->stampS(0), frames[0].stamp_s, 1e-6);
  EXPECT_NEAR(reader->stampS(1), frames[2].stamp_s, 1e-6);
  EXPECT_NE(reader->describe().find("1 depth images without"), std::string::npos)
      << reader->describe();
}

TEST(TumReader, FramesOutsideTheGroundTruthHaveNoPose) {
  TempDir dir;
  std::vector<RgbdFrame> frames = MakeFrames(3);
  frames[2].has_pose = false;  // not written to groundtruth.txt
  frames[1].has_pose = false;
  WriteSequence(RecordingFormat::kTum, dir.str(), frames);
  auto reader = MakeReader(RecordingFormat::kTum, RecordingConfig());
  ASSERT_TRUE(reader->open(dir.str()).ok());
  RgbdFrame f;
  ASSERT_TRUE(reader->read(0, &f).ok());
  EXPECT_TRUE(f.has_pose);
  ASSERT_TRUE(reader->read(2, &f).ok());
  EXPECT_FALSE(f.has_pose);
}

TEST(Readers, MissingOrDamagedImageIsAnErrorNamingTheFileAndTheFrameIsUntouched) {
  for (RecordingFormat format :
       {RecordingFormat::kTum, RecordingFormat::kRedwood, RecordingFormat::kSevenScenes}) {
    SCOPED_TRACE(FormatName(format));
    TempDir dir;
    WriteSequence(format, dir.str(), MakeFrames(3));
    auto reader = MakeReader(format, RecordingConfig());
    ASSERT_TRUE(reader->open(dir.str()).ok());
    RgbdFrame good;
    ASSERT_TRUE(reader->read(0, &good).ok());
    // Frame 1: its colour image truncated to half, frame 2: its depth image deleted.
    RgbdFrame probe;
    ASSERT_TRUE(reader->read(1, &probe).ok());
    const std::string rgb1 = probe.rgb_path;
    ASSERT_TRUE(reader->read(2, &probe).ok());
    const std::string depth2 = probe.depth_path;
    const auto size = std::filesystem::file_size(rgb1);
    std::filesystem::resize_file(rgb1, size / 2);
    std::filesystem::remove(depth2);
    RgbdFrame f = good;
    Status s = reader->read(1, &f);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(rgb1), std::string::npos) << s.message();
    EXPECT_EQ(f.depth_path, good.depth_path);  // untouched
    s = reader->read(2, &f);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(depth2), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("not found"), std::string::npos) << s.message();
  }
}

TEST(Readers, BrokenIndexFilesNameTheFile) {
  TempDir dir;
  WriteSequence(RecordingFormat::kTum, dir / "tum", MakeFrames(2));
  WriteText(dir / "tum/groundtruth.txt", "100.0 0 0 0 0 0 0 1\n100.1 0 0 0 0 0\n");
  Status s = MakeReader(RecordingFormat::kTum, RecordingConfig())->open(dir / "tum");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("groundtruth.txt:2"), std::string::npos) << s.message();
  std::filesystem::remove(dir / "tum/groundtruth.txt");
  s = MakeReader(RecordingFormat::kTum, RecordingConfig())->open(dir / "tum");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("groundtruth.txt"), std::string::npos) << s.message();

  WriteSequence(RecordingFormat::kRedwood, dir / "redwood", MakeFrames(2));
  WriteText(dir / "redwood/trajectory.log", "0 0 1\n1 0 0 0\n0 1 0 0\n");
  s = MakeReader(RecordingFormat::kRedwood, RecordingConfig())->open(dir / "redwood");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("trajectory.log"), std::string::npos) << s.message();
  std::filesystem::remove(dir / "redwood/color/000001.png");
  s = MakeReader(RecordingFormat::kRedwood, RecordingConfig())->open(dir / "redwood");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("counts must match"), std::string::npos) << s.message();

  WriteSequence(RecordingFormat::kSevenScenes, dir / "7s", MakeFrames(2));
  WriteText(dir / "7s/frame-000001.pose.txt", "1 0 0 0\n0 1 0 0\n0 0 1\n0 0 0 1\n");
  auto reader = MakeReader(RecordingFormat::kSevenScenes, RecordingConfig());
  ASSERT_TRUE(reader->open(dir / "7s").ok());
  RgbdFrame f;
  s = reader->read(1, &f);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("frame-000001.pose.txt:3"), std::string::npos) << s.message();

  RecordingFormat format;
  s = DetectFormat(dir.str(), &format);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not a known layout"), std::string::npos) << s.message();
}

TEST(ImageIo, EightBitImageIsNotDepth) {
  TempDir dir;
  cv::imwrite(dir / "d.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
  cv::Mat depth;
  const Status s = ReadDepthImage(dir / "d.png", 1000.0, &depth);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("16-bit"), std::string::npos) << s.message();
}

TEST(ImageIo, SevenScenesInvalidValueIsNaN) {
  TempDir dir;
  cv::Mat raw(1, 3, CV_16UC1);
  raw.at<std::uint16_t>(0, 0) = 0;
  raw.at<std::uint16_t>(0, 1) = 65535;
  raw.at<std::uint16_t>(0, 2) = 1234;
  cv::imwrite(dir / "d.png", raw);
  cv::Mat depth;
  ASSERT_TRUE(ReadDepthImage(dir / "d.png", 1000.0, &depth).ok());
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 0)));
  EXPECT_TRUE(std::isnan(depth.at<float>(0, 1)));
  EXPECT_FLOAT_EQ(depth.at<float>(0, 2), 1.234f);
}

// The real frame pair of the TUM RGB-D benchmark (fr1, Kinect v1): read at its 5000 per metre.
TEST(RealTumFrame, DepthScaleGivesPlausibleDepths) {
  const std::string dir = ASU_RGBD_SAMPLES_DIR;
  if (!std::filesystem::exists(dir + "/TUM_depth.png")) {
    GTEST_SKIP() << "no " << dir << "/TUM_depth.png (../shared/data/rgbd_samples absent)";
  }
  cv::Mat depth, rgb;
  ASSERT_TRUE(ReadRgbdImages(dir + "/TUM_depth.png", dir + "/TUM_color.png",
                             DefaultDepthUnitsPerM(RecordingFormat::kTum), &depth, &rgb)
                  .ok());
  EXPECT_EQ(depth.cols, 640);
  EXPECT_EQ(depth.rows, 480);
  std::vector<float> valid;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      if (!std::isnan(depth.at<float>(v, u))) valid.push_back(depth.at<float>(v, u));
    }
  }
  ASSERT_GT(valid.size(), depth.total() / 2) << "most pixels of a Kinect frame have a depth";
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  const float median = valid[valid.size() / 2];
  EXPECT_GT(median, 0.5f);
  EXPECT_LT(median, 5.0f);
  const auto [lo, hi] = std::minmax_element(valid.begin(), valid.end());
  EXPECT_GE(*lo, 0.3f);   // a Kinect v1 sees nothing nearer
  EXPECT_LE(*hi, 10.0f);  // nor beyond
  // At the millimetre scale of the other layouts the same pixels would read 5 times deeper.
  cv::Mat depth_mm;
  ASSERT_TRUE(ReadDepthImage(dir + "/TUM_depth.png", 1000.0, &depth_mm).ok());
  EXPECT_GT(cv::mean(depth_mm, depth == depth)[0], 4.0 * cv::mean(depth, depth == depth)[0]);
}

}  // namespace
}  // namespace asu::recordings
