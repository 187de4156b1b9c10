// Open3D's camera intrinsics file (camera_intrinsic.json, as its Redwood samples carry it):
// {"width": W, "height": H, "intrinsic_matrix": [fx, 0, 0, 0, fy, 0, cx, cy, 1]} (column-major 3 x
// 3). The player uses it when the recording's folder has one and no intrinsics were given.
#pragma once

#include <string>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"

namespace asu::recordings {

// Errors name the file and what is wrong; *camera is unchanged then.
Status ReadOpen3dIntrinsics(const std::string& path, PinholeCamera* camera);
Status WriteOpen3dIntrinsics(const std::string& path, const PinholeCamera& camera);

}  // namespace asu::recordings
