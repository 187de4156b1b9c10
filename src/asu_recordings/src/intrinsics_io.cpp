#include "asu_recordings/intrinsics_io.h"

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

namespace asu::recordings {

Status ReadOpen3dIntrinsics(const std::string& path, PinholeCamera* camera) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": file not found or not readable");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return Status::Error(path + ": not JSON: " + e.what());
  }
  const auto width = j.find("width"), height = j.find("height"), m = j.find("intrinsic_matrix");
  if (width == j.end() || height == j.end() || m == j.end() || !width->is_number_integer() ||
      !height->is_number_integer() || !m->is_array() || m->size() != 9) {
    return Status::Error(path + ": expected integer width, height and a 9-number intrinsic_matrix");
  }
  for (const auto& v : *m) {
    if (!v.is_number()) return Status::Error(path + ": intrinsic_matrix holds a non-number");
  }
  PinholeCamera c;
  c.width_px = width->get<int>();
  c.height_px = height->get<int>();
  c.fx_px = (*m)[0].get<double>();
  c.fy_px = (*m)[4].get<double>();
  c.cx_px = (*m)[6].get<double>();
  c.cy_px = (*m)[7].get<double>();
  if (Status s = c.validate(); !s.ok()) return Status::Error(path + ": " + s.message());
  *camera = c;
  return Status::Ok();
}

Status WriteOpen3dIntrinsics(const std::string& path, const PinholeCamera& c) {
  std::ofstream out(path);
  out << std::setprecision(12) << "{\n  \"width\": " << c.width_px
      << ",\n  \"height\": " << c.height_px << ",\n  \"intrinsic_matrix\": [" << c.fx_px
      << ", 0, 0, 0, " << c.fy_px << ", 0, " << c.cx_px << ", " << c.cy_px << ", 1]\n}\n";
  if (!out) return Status::Error("cannot write " + path);
  return Status::Ok();
}

}  // namespace asu::recordings
