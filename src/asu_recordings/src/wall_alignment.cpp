#include "asu_recordings/wall_alignment.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <sstream>

namespace asu::recordings {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kQuarter = kPi / 2.0;
constexpr int kBins = 90;  // 1 deg each over the 90 deg period

// The azimuth modulo 90 deg, in [0, 90) deg as radians.
double AzimuthMod90(const Vector3d& n) {
  double a = std::fmod(std::atan2(n.y(), n.x()), kQuarter);
  if (a < 0.0) a += kQuarter;
  return a;
}

// Distance between two angles on the 90-deg circle.
double Mod90Distance(double a, double b) {
  double d = std::fmod(std::abs(a - b), kQuarter);
  return std::min(d, kQuarter - d);
}

// The circular mean, on the 90-deg circle, of the azimuths within window of `centre`; keeps
// `centre` when none is.
double RefineMode(const std::vector<double>& azimuths, double centre, double window) {
  std::complex<double> sum(0.0, 0.0);
  for (double a : azimuths) {
    if (Mod90Distance(a, centre) <= window) sum += std::polar(1.0, 4.0 * a);
  }
  if (std::abs(sum) < 1e-12) return centre;
  double mean = std::arg(sum) / 4.0;
  if (mean < 0.0) mean += kQuarter;
  return mean;
}

}  // namespace

Status WallAlignmentConfig::validate() const {
  if (pixel_stride < 1) return Status::Error("wall_pixel_stride must be >= 1");
  if (!(min_depth_m >= 0.0) || !(max_depth_m > min_depth_m)) {
    return Status::Error("wall_min_depth_m and wall_max_depth_m: need 0 <= min < max");
  }
  if (!(patch_radius_m > 0.0)) return Status::Error("wall_patch_radius_m must be > 0");
  if (!(max_curvature > 0.0 && max_curvature <= 1.0 / 3.0)) {
    return Status::Error("wall_max_curvature must be in (0, 1/3]");
  }
  if (!(max_tilt_deg > 0.0 && max_tilt_deg < 45.0)) {
    return Status::Error("wall_max_tilt_deg must be in (0, 45)");
  }
  if (!(smoothing_deg >= 0.0 && smoothing_deg <= 10.0)) {
    return Status::Error("wall_smoothing_deg must be in [0, 10]");
  }
  if (!(window_deg > 0.0 && window_deg <= 20.0)) {
    return Status::Error("wall_window_deg must be in (0, 20]");
  }
  if (min_normals < 1) return Status::Error("wall_min_normals must be >= 1");
  if (!(min_support > 0.0 && min_support <= 1.0)) {
    return Status::Error("wall_min_support must be in (0, 1]");
  }
  return Status::Ok();
}

bool WallSamples::add(const RgbdFrame& frame, const PinholeCamera& camera,
                      const WallAlignmentConfig& config) {
  if (!frame.has_pose || frame.depth_m.type() != CV_32FC1) return false;
  const cv::Mat& depth = frame.depth_m;
  const Eigen::Matrix3d& R = frame.T_world_camera.linear();
  constexpr int kSide = 5;  // samples per side of a patch
  std::array<Vector3d, kSide * kSide> pts;
  for (int v = config.pixel_stride / 2; v < depth.rows; v += config.pixel_stride) {
    for (int u = config.pixel_stride / 2; u < depth.cols; u += config.pixel_stride) {
      const double z0 = depth.at<float>(v, u);
      if (!(z0 >= config.min_depth_m && z0 <= config.max_depth_m)) continue;
      // The patch's half-width in pixels at this depth; at least 2 px so that samples differ.
      const int r =
          std::max(2, static_cast<int>(std::lround(config.patch_radius_m * camera.fx_px / z0)));
      if (u - r < 0 || v - r < 0 || u + r >= depth.cols || v + r >= depth.rows) continue;
      int n = 0;
      Vector3d centroid = Vector3d::Zero();
      for (int j = 0; j < kSide; ++j) {
        const int vv = v - r + (2 * r * j) / (kSide - 1);
        for (int i = 0; i < kSide; ++i) {
          const int uu = u - r + (2 * r * i) / (kSide - 1);
          const double z = depth.at<float>(vv, uu);
          // A depth jump (an edge in front of the background) is not the same surface.
          if (!(z >= config.min_depth_m && std::abs(z - z0) < 0.25 * z0)) continue;
          pts[n] = camera.backProject(uu, vv, z);
          centroid += pts[n];
          ++n;
        }
      }
      if (n < kSide * kSide * 3 / 4) continue;
      centroid /= n;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (int k = 0; k < n; ++k) cov += (pts[k] - centroid) * (pts[k] - centroid).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(cov);
      const Vector3d ev = es.eigenvalues();  // ascending
      const double sum = ev.sum();
      if (!(sum > 0.0) || ev(0) > config.max_curvature * sum) continue;
      normals_world.push_back((R * es.eigenvectors().col(0)).normalized());
    }
  }
  ++frames;
  return true;
}

WallAlignment EstimateWallAlignment(const WallSamples& s, const Eigen::Matrix3d& R_map_world,
                                    const WallAlignmentConfig& config) {
  WallAlignment out;
  out.normals = static_cast<int>(s.normals_world.size());
  const double max_nz = std::sin(config.max_tilt_deg * kDeg);
  std::vector<double> azimuths;
  azimuths.reserve(s.normals_world.size());
  for (const Vector3d& n_world : s.normals_world) {
    const Vector3d n = R_map_world * n_world;
    if (std::abs(n.z()) <= max_nz) azimuths.push_back(AzimuthMod90(n));
  }
  out.vertical_normals = static_cast<int>(azimuths.size());
  std::ostringstream ss;
  ss.precision(3);
  if (out.vertical_normals < config.min_normals) {
    ss << "walls not aligned, the heading is kept: " << out.vertical_normals
       << " vertical-surface normals of " << out.normals << " from " << s.frames << " frames, "
       << config.min_normals << " needed";
    out.message = ss.str();
    return out;
  }
  // Histogram on the 90-deg circle, smoothed circularly, and its highest bin.
  std::array<double, kBins> hist{};
  for (double a : azimuths) hist[std::min(kBins - 1, static_cast<int>(a / kDeg))] += 1.0;
  std::array<double, kBins> smooth{};
  const int reach = static_cast<int>(std::ceil(3.0 * config.smoothing_deg));
  for (int b = 0; b < kBins; ++b) {
    for (int k = -reach; k <= reach; ++k) {
      const double w = config.smoothing_deg > 0.0
                           ? std::exp(-0.5 * k * k / (config.smoothing_deg * config.smoothing_deg))
                           : 1.0;
      smooth[b] += w * hist[((b + k) % kBins + kBins) % kBins];
    }
  }
  const int best =
      static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  const double window = config.window_deg * kDeg;
  double mode = (best + 0.5) * kDeg;
  for (int it = 0; it < 3; ++it) mode = RefineMode(azimuths, mode, window);
  int within = 0;
  for (double a : azimuths) within += Mod90Distance(a, mode) <= window ? 1 : 0;
  out.support = static_cast<double>(within) / out.vertical_normals;
  // The walls' normals are at `mode` (mod 90): turning by -mode puts them on the axes; of the
  // four such turns, the one in (-45, 45].
  double yaw = -mode;
  while (yaw <= -kPi / 4.0) yaw += kQuarter;
  while (yaw > kPi / 4.0) yaw -= kQuarter;
  if (out.support < config.min_support) {
    ss << "no clear wall direction, the heading is kept: " << 100.0 * out.support << "% of "
       << out.vertical_normals << " vertical-surface normals within " << config.window_deg
       << " deg of the best direction (" << mode / kDeg << " deg mod 90), "
       << 100.0 * config.min_support << "% needed";
    out.message = ss.str();
    return out;
  }
  out.found = true;
  out.yaw_rad = yaw;
  ss << "walls aligned: the map turned by " << yaw / kDeg << " deg about z; " << 100.0 * out.support
     << "% of " << out.vertical_normals << " vertical-surface normals within " << config.window_deg
     << " deg of the walls' axes";
  out.message = ss.str();
  return out;
}

Isometry3d TurnAboutZ(const Isometry3d& T_map_world, double yaw_rad) {
  Isometry3d Rz = Isometry3d::Identity();
  Rz.linear() = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()).toRotationMatrix();
  return Rz * T_map_world;
}

}  // namespace asu::recordings
