// Reading the images of a recording. Every error names the file and says what is wrong with it.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

#include "asu_core/status.h"

namespace asu::recordings {

// A 16-bit single-channel PNG of depth in 1 / units_per_m metres into CV_32FC1 metres. 0 (no
// return, every layout) and 65535 (7-Scenes' "invalid") become NaN. 8-bit or colour images
// are refused: they are not depth.
Status ReadDepthImage(const std::string& path, double units_per_m, cv::Mat* depth_m);

// An 8-bit colour image (PNG or JPEG; grey images are expanded) into CV_8UC3 R G B.
Status ReadColorImage(const std::string& path, cv::Mat* rgb);

// Both images of a frame; the colour image must have the depth image's size (registered).
Status ReadRgbdImages(const std::string& depth_path, const std::string& rgb_path,
                      double units_per_m, cv::Mat* depth_m, cv::Mat* rgb);

// The writers of the layouts (tests, the simulator's sequence tool): depth as 16-bit PNG with
// NaN, +-inf, <= 0 and values beyond 65534 units written as 0; colour from R G B.
Status WriteDepthImage(const std::string& path, const cv::Mat& depth_m, double units_per_m);
Status WriteColorImage(const std::string& path, const cv::Mat& rgb);

}  // namespace asu::recordings
