// The labelled surface of a run as a file: per surface voxel its centre, class colour, class id
// and confidence, as a binary little-endian PLY (element vertex: float x y z, uchar red green
// blue, ushort class, float confidence; one "comment class ID NAME" line per catalog class), which
// MeshLab, CloudCompare, Open3D and PCL read; and the class shares of those voxels.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"

namespace asu::recordings {

struct LabelledPoint {
  float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
  std::array<std::uint8_t, 3> rgb = {0, 0, 0};
  ClassId label = 0;
  float confidence = 0.0f;
};

// Written to PATH.tmp and renamed: a failed save leaves no half file under the name.
Status SaveLabelledPly(const std::string& path, const std::vector<LabelledPoint>& points);
// Reads what SaveLabelledPly wrote (and only that layout); errors name the file.
Status LoadLabelledPly(const std::string& path, std::vector<LabelledPoint>* points);

// Voxels per class id (index = id; labels >= kNumClasses are counted in the last entry).
std::array<std::size_t, kNumClasses + 1> CountClasses(const std::vector<LabelledPoint>& points);
// {"voxels": N, "classes": {"wall": {"voxels": n, "share": f}, ...}} for the classes present.
std::string ClassSharesJson(const std::vector<LabelledPoint>& points);

}  // namespace asu::recordings
