// Writes a rendered frame as PNG files: rgb.png (8-bit colour), depth.png (16-bit millimetres,
// 0 = invalid, the common Kinect convention), label.png (16-bit class ids), label_color.png
// (catalog colours, for people) and instance.png (16-bit instance ids).
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_sim/renderer.h"

namespace asu::sim {

Status SaveFramePngs(const RenderedFrame& frame, const std::string& directory,
                     const std::string& prefix = "");

}  // namespace asu::sim
