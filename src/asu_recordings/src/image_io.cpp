#include "asu_recordings/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <limits>

namespace asu::recordings {
namespace {

bool FileExists(const std::string& path) { return std::ifstream(path).good(); }

Status ReadError(const std::string& kind, const std::string& path) {
  if (!FileExists(path)) return Status::Error(kind + " image " + path + ": file not found");
  return Status::Error(kind + " image " + path + ": not a readable image (damaged or truncated?)");
}

}  // namespace

Status ReadDepthImage(const std::string& path, double units_per_m, cv::Mat* depth_m) {
  if (!(units_per_m > 0.0)) return Status::Error("depth units per metre must be > 0");
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return Status::Error("depth image " + path + ": " + e.what());
  }
  if (raw.empty()) return ReadError("depth", path);
  if (raw.type() != CV_16UC1) {
    return Status::Error("depth image " + path +
                         ": expected a 16-bit single-channel image (depth), got an 8-bit one");
  }
  cv::Mat out(raw.rows, raw.cols, CV_32FC1);
  const float scale = static_cast<float>(1.0 / units_per_m);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int r = 0; r < raw.rows; ++r) {
    const std::uint16_t* in = raw.ptr<std::uint16_t>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < raw.cols; ++c) {
      o[c] = (in[c] == 0 || in[c] == 65535) ? nan : static_cast<float>(in[c]) * scale;
    }
  }
  *depth_m = out;
  return Status::Ok();
}

Status ReadColorImage(const std::string& path, cv::Mat* rgb) {
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return Status::Error("colour image " + path + ": " + e.what());
  }
  if (bgr.empty()) return ReadError("colour", path);
  cv::Mat out;
  cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  *rgb = out;
  return Status::Ok();
}

Status ReadRgbdImages(const std::string& depth_path, const std::string& rgb_path,
                      double units_per_m, cv::Mat* depth_m, cv::Mat* rgb) {
  cv::Mat d, c;
  if (Status s = ReadDepthImage(depth_path, units_per_m, &d); !s.ok()) return s;
  if (Status s = ReadColorImage(rgb_path, &c); !s.ok()) return s;
  if (d.size() != c.size()) {
    return Status::Error("colour image " + rgb_path + " is " + std::to_string(c.cols) + "x" +
                         std::to_string(c.rows) + " but depth image " + depth_path + " is " +
                         std::to_string(d.cols) + "x" + std::to_string(d.rows) +
                         " (registered images of one size expected)");
  }
  *depth_m = d;
  *rgb = c;
  return Status::Ok();
}

Status WriteDepthImage(const std::string& path, const cv::Mat& depth_m, double units_per_m) {
  if (depth_m.type() != CV_32FC1) return Status::Error("depth to write must be CV_32FC1");
  cv::Mat raw(depth_m.rows, depth_m.cols, CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    std::uint16_t* o = raw.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = std::round(static_cast<double>(in[c]) * units_per_m);
      o[c] = (std::isfinite(v) && v > 0.0 && v <= 65534.0) ? static_cast<std::uint16_t>(v) : 0;
    }
  }
  try {
    if (!cv::imwrite(path, raw)) return Status::Error("cannot write depth image " + path);
  } catch (const cv::Exception& e) {
    return Status::Error("cannot write depth image " + path + ": " + e.what());
  }
  return Status::Ok();
}

Status WriteColorImage(const std::string& path, const cv::Mat& rgb) {
  if (rgb.type() != CV_8UC3) return Status::Error("colour to write must be CV_8UC3");
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  try {
    if (!cv::imwrite(path, bgr)) return Status::Error("cannot write colour image " + path);
  } catch (const cv::Exception& e) {
    return Status::Error("cannot write colour image " + path + ": " + e.what());
  }
  return Status::Ok();
}

}  // namespace asu::recordings
