#include "asu_sim/frame_io.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "asu_core/class_catalog.h"

namespace asu::sim {

Status SaveFramePngs(const RenderedFrame& f, const std::string& directory, const std::string& prefix) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return Status::Error(directory + ": cannot create directory: " + ec.message());
  const int w = f.width_px, h = f.height_px;
  cv::Mat bgr(h, w, CV_8UC3), depth_mm(h, w, CV_16UC1), label(h, w, CV_16UC1),
      label_color(h, w, CV_8UC3), instance(h, w, CV_16UC1);
  for (int i = 0; i < w * h; ++i) {
    const int r = i / w, c = i % w;
    bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(f.rgb[3 * i + 2], f.rgb[3 * i + 1], f.rgb[3 * i]);
    const float d = f.depth_m[i];
    depth_mm.at<std::uint16_t>(r, c) =
        std::isfinite(d) && d > 0.0f ? static_cast<std::uint16_t>(std::min(65535.0f, std::round(d * 1000.0f))) : 0;
    const ClassId cls = f.class_id[i] < kNumClasses ? f.class_id[i] : 0;
    label.at<std::uint16_t>(r, c) = cls;
    const auto& rgb = ClassInfoOf(cls).rgb;
    label_color.at<cv::Vec3b>(r, c) = cv::Vec3b(rgb[2], rgb[1], rgb[0]);
    instance.at<std::uint16_t>(r, c) = f.instance_id[i];
  }
  const std::string base = directory + "/" + prefix;
  const std::pair<const char*, const cv::Mat*> images[] = {{"rgb.png", &bgr},
                                                           {"depth.png", &depth_mm},
                                                           {"label.png", &label},
                                                           {"label_color.png", &label_color},
                                                           {"instance.png", &instance}};
  for (const auto& [name, mat] : images) {
    try {
      if (!cv::imwrite(base + name, *mat)) return Status::Error(base + name + ": cannot write PNG");
    } catch (const cv::Exception& e) {
      return Status::Error(base + name + ": " + e.what());
    }
  }
  return Status::Ok();
}

}  // namespace asu::sim
