#include "asu_recordings/labelled_surface.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace asu::recordings {
namespace {

constexpr std::size_t kRecordBytes = 3 * 4 + 3 + 2 + 4;

std::string Header(std::size_t n) {
  std::ostringstream ss;
  ss << "ply\nformat binary_little_endian 1.0\ncomment ASU labelled surface (asu_recordings)\n";
  for (const ClassInfo& c : ClassCatalog()) ss << "comment class " << c.id << ' ' << c.name << '\n';
  ss << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "property ushort class\nproperty float confidence\nend_header\n";
  return ss.str();
}

// Little-endian hosts only (x86, ARM as Debian runs them): the fields are copied as they are.
void Pack(const LabelledPoint& p, char* out) {
  std::memcpy(out, &p.x_m, 4);
  std::memcpy(out + 4, &p.y_m, 4);
  std::memcpy(out + 8, &p.z_m, 4);
  std::memcpy(out + 12, p.rgb.data(), 3);
  std::memcpy(out + 15, &p.label, 2);
  std::memcpy(out + 17, &p.confidence, 4);
}

}  // namespace

Status SaveLabelledPly(const std::string& path, const std::vector<LabelledPoint>& points) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return Status::Error("cannot write " + tmp);
    out << Header(points.size());
    std::vector<char> buf(kRecordBytes * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) Pack(points[i], buf.data() + i * kRecordBytes);
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (!out) return Status::Error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return Status::Error("cannot rename " + tmp + " to " + path);
  }
  return Status::Ok();
}

Status LoadLabelledPly(const std::string& path, std::vector<LabelledPoint>* points) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": file not found or not readable");
  std::string line, header;
  std::size_t n = 0;
  bool have_count = false;
  while (std::getline(in, line)) {
    if (line == "end_header") break;
    header += line + "\n";
    if (line.rfind("element vertex ", 0) == 0) {
      n = std::stoul(line.substr(15));
      have_count = true;
    }
  }
  if (line != "end_header" || !have_count) return Status::Error(path + ": not a PLY header");
  if (header + "end_header\n" != Header(n)) {
    return Status::Error(path + ": not the labelled-surface layout of SaveLabelledPly");
  }
  std::vector<char> buf(kRecordBytes * n);
  in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (static_cast<std::size_t>(in.gcount()) != buf.size()) {
    return Status::Error(path + ": truncated (" + std::to_string(n) + " vertices announced)");
  }
  points->assign(n, LabelledPoint());
  for (std::size_t i = 0; i < n; ++i) {
    const char* b = buf.data() + i * kRecordBytes;
    LabelledPoint& p = (*points)[i];
    std::memcpy(&p.x_m, b, 4);
    std::memcpy(&p.y_m, b + 4, 4);
    std::memcpy(&p.z_m, b + 8, 4);
    std::memcpy(p.rgb.data(), b + 12, 3);
    std::memcpy(&p.label, b + 15, 2);
    std::memcpy(&p.confidence, b + 17, 4);
  }
  return Status::Ok();
}

std::array<std::size_t, kNumClasses + 1> CountClasses(const std::vector<LabelledPoint>& points) {
  std::array<std::size_t, kNumClasses + 1> counts{};
  for (const LabelledPoint& p : points) ++counts[p.label < kNumClasses ? p.label : kNumClasses];
  return counts;
}

std::string ClassSharesJson(const std::vector<LabelledPoint>& points) {
  const auto counts = CountClasses(points);
  std::ostringstream ss;
  ss << "{\n  \"voxels\": " << points.size() << ",\n  \"classes\": {";
  bool first = true;
  for (int id = 0; id <= kNumClasses; ++id) {
    if (counts[id] == 0) continue;
    const char* name = id < kNumClasses ? ClassName(static_cast<ClassId>(id)) : "invalid";
    char share[32];
    std::snprintf(share, sizeof(share), "%.6f", static_cast<double>(counts[id]) / points.size());
    ss << (first ? "\n" : ",\n") << "    \"" << name << "\": {\"id\": " << id
       << ", \"voxels\": " << counts[id] << ", \"share\": " << share << "}";
    first = false;
  }
  ss << (first ? "}\n}\n" : "\n  }\n}\n");
  return ss.str();
}

}  // namespace asu::recordings
