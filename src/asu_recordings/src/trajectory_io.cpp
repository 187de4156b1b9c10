#include "asu_recordings/trajectory_io.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace asu::recordings {
namespace {

Status LineError(const std::string& path, int line, const std::string& what) {
  return Status::Error(path + ":" + std::to_string(line) + ": " + what);
}

Status OpenForReading(const std::string& path, std::ifstream* in) {
  in->open(path);
  if (!in->is_open()) return Status::Error(path + ": file not found or not readable");
  return Status::Ok();
}

// Blank lines and '#' comments are skipped.
bool IsContent(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first != std::string::npos && line[first] != '#';
}

// Exactly n finite numbers on the line.
bool ParseNumbers(const std::string& line, int n, double* values) {
  std::istringstream ss(line);
  for (int i = 0; i < n; ++i) {
    if (!(ss >> values[i]) || !std::isfinite(values[i])) return false;
  }
  std::string rest;
  return !(ss >> rest);
}

bool WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

Status IsometryFromMatrix(const Eigen::Matrix4d& M, double tolerance, Isometry3d* T) {
  if (!M.allFinite()) return Status::Error("matrix has non-finite entries");
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6) {
    return Status::Error("bottom row is not 0 0 0 1");
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double err = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > tolerance || R.determinant() <= 0.0) {
    return Status::Error("rotation part is not a rotation (orthonormality error " +
                         std::to_string(err) + ")");
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  T->setIdentity();
  T->linear() = svd.matrixU() * svd.matrixV().transpose();
  T->translation() = M.topRightCorner<3, 1>();
  return Status::Ok();
}

Status ReadTumTrajectory(const std::string& path, std::vector<StampedPose>* poses) {
  std::ifstream in;
  if (Status s = OpenForReading(path, &in); !s.ok()) return s;
  std::vector<StampedPose> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!IsContent(line)) continue;
    double v[8];
    if (!ParseNumbers(line, 8, v)) {
      return LineError(path, n, "expected 'timestamp tx ty tz qx qy qz qw' (8 numbers)");
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-6) return LineError(path, n, "zero quaternion");
    out.push_back({v[0], MakeIsometry(Vector3d(v[1], v[2], v[3]), q)});
  }
  std::stable_sort(out.begin(), out.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.stamp_s < b.stamp_s;
  });
  *poses = std::move(out);
  return Status::Ok();
}

Status WriteTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ostringstream ss;
  ss << "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n" << std::setprecision(9);
  for (const StampedPose& p : poses) {
    const Eigen::Quaterniond q(p.T_world_camera.linear());
    const Vector3d t = p.T_world_camera.translation();
    ss << std::fixed << std::setprecision(6) << p.stamp_s << std::defaultfloat
       << std::setprecision(9) << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x()
       << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  if (!WriteFile(path, ss.str())) return Status::Error("cannot write " + path);
  return Status::Ok();
}

Status ReadTumFileList(const std::string& path, std::vector<StampedFile>* files) {
  std::ifstream in;
  if (Status s = OpenForReading(path, &in); !s.ok()) return s;
  std::vector<StampedFile> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!IsContent(line)) continue;
    std::istringstream ss(line);
    StampedFile f;
    std::string rest;
    if (!(ss >> f.stamp_s >> f.path) || !std::isfinite(f.stamp_s) || (ss >> rest)) {
      return LineError(path, n, "expected 'timestamp filename'");
    }
    out.push_back(f);
  }
  std::stable_sort(out.begin(), out.end(), [](const StampedFile& a, const StampedFile& b) {
    return a.stamp_s < b.stamp_s;
  });
  *files = std::move(out);
  return Status::Ok();
}

Status WriteTumFileList(const std::string& path, const std::vector<StampedFile>& files) {
  std::ostringstream ss;
  ss << "# timestamp filename\n" << std::fixed << std::setprecision(6);
  for (const StampedFile& f : files) ss << f.stamp_s << ' ' << f.path << '\n';
  if (!WriteFile(path, ss.str())) return Status::Error("cannot write " + path);
  return Status::Ok();
}

bool InterpolatePose(const std::vector<StampedPose>& poses, double stamp_s, double max_gap_s,
                     Isometry3d* T_world_camera) {
  if (poses.empty() || stamp_s < poses.front().stamp_s || stamp_s > poses.back().stamp_s) {
    return false;
  }
  auto hi = std::lower_bound(poses.begin(), poses.end(), stamp_s,
                             [](const StampedPose& p, double t) { return p.stamp_s < t; });
  if (hi->stamp_s == stamp_s) {
    *T_world_camera = hi->T_world_camera;
    return true;
  }
  const auto lo = hi - 1;
  const double dt = hi->stamp_s - lo->stamp_s;
  if (dt > max_gap_s) return false;
  const double a = (stamp_s - lo->stamp_s) / dt;
  const Eigen::Quaterniond q0(lo->T_world_camera.linear()), q1(hi->T_world_camera.linear());
  const Vector3d t =
      (1.0 - a) * lo->T_world_camera.translation() + a * hi->T_world_camera.translation();
  *T_world_camera = MakeIsometry(t, q0.slerp(a, q1));
  return true;
}

Status ReadTrajectoryLog(const std::string& path, std::vector<IndexedPose>* poses) {
  std::ifstream in;
  if (Status s = OpenForReading(path, &in); !s.ok()) return s;
  std::vector<IndexedPose> out;
  std::string line;
  int n = 0;
  auto next_line = [&](std::string* l) {
    while (std::getline(in, *l)) {
      ++n;
      if (l->find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  while (next_line(&line)) {
    double meta[3];
    if (!ParseNumbers(line, 3, meta) || meta[0] != std::floor(meta[0]) || meta[0] < 0) {
      return LineError(path, n, "expected a metadata line of three integers 'frame id id'");
    }
    const int meta_line = n;
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      double row[4];
      if (!next_line(&line)) {
        return LineError(
            path, n,
            "file ends inside the matrix of the block at line " + std::to_string(meta_line));
      }
      if (!ParseNumbers(line, 4, row))
        return LineError(path, n, "expected 4 numbers of a matrix row");
      M.row(r) << row[0], row[1], row[2], row[3];
    }
    IndexedPose p;
    p.frame = static_cast<int>(meta[0]);
    if (!out.empty() && p.frame <= out.back().frame) {
      return LineError(path, meta_line,
                       "frame index " + std::to_string(p.frame) + " does not increase");
    }
    if (Status s = IsometryFromMatrix(M, 1e-3, &p.T_world_camera); !s.ok()) {
      return LineError(path, meta_line,
                       "block of frame " + std::to_string(p.frame) + ": " + s.message());
    }
    out.push_back(p);
  }
  *poses = std::move(out);
  return Status::Ok();
}

Status WriteTrajectoryLog(const std::string& path, const std::vector<IndexedPose>& poses) {
  std::ostringstream ss;
  ss << std::setprecision(12);
  for (const IndexedPose& p : poses) {
    ss << p.frame << ' ' << p.frame << ' ' << p.frame + 1 << '\n';
    const Eigen::Matrix4d M = p.T_world_camera.matrix();
    for (int r = 0; r < 4; ++r) {
      ss << M(r, 0) << ' ' << M(r, 1) << ' ' << M(r, 2) << ' ' << M(r, 3) << '\n';
    }
  }
  if (!WriteFile(path, ss.str())) return Status::Error("cannot write " + path);
  return Status::Ok();
}

Status ReadPoseMatrixFile(const std::string& path, Isometry3d* T_world_camera) {
  std::ifstream in;
  if (Status s = OpenForReading(path, &in); !s.ok()) return s;
  Eigen::Matrix4d M;
  std::string line;
  int row = 0, n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!IsContent(line)) continue;
    double v[4];
    if (row >= 4) return LineError(path, n, "more than 4 rows");
    if (!ParseNumbers(line, 4, v)) return LineError(path, n, "expected 4 numbers of a matrix row");
    M.row(row++) << v[0], v[1], v[2], v[3];
  }
  if (row < 4) {
    return Status::Error(path + ": " + std::to_string(row) + " of the 4 matrix rows (truncated?)");
  }
  if (Status s = IsometryFromMatrix(M, 1e-2, T_world_camera); !s.ok()) {
    return Status::Error(path + ": " + s.message());
  }
  return Status::Ok();
}

Status WritePoseMatrixFile(const std::string& path, const Isometry3d& T_world_camera) {
  std::ostringstream ss;
  ss << std::setprecision(12);
  const Eigen::Matrix4d M = T_world_camera.matrix();
  for (int r = 0; r < 4; ++r) {
    ss << M(r, 0) << '\t' << M(r, 1) << '\t' << M(r, 2) << '\t' << M(r, 3) << '\n';
  }
  if (!WriteFile(path, ss.str())) return Status::Error("cannot write " + path);
  return Status::Ok();
}

}  // namespace asu::recordings
