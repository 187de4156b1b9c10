#include "asu_recordings/floor_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace asu::recordings {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long kLocalWindow = 400;               // pool entries either side (~5 sampled rows)
constexpr std::size_t kMaxScoredPoints = 30000;  // per candidate
constexpr double kMaxBelowShare = 0.05;          // of a lowest plane's inliers
constexpr double kMinSpreadM = 0.15;             // between a candidate's three points

struct Plane {
  Vector3d n = Vector3d::UnitZ();
  double d = 0.0;
  double distance(const Vector3d& p) const { return n.dot(p) + d; }
};

// Cameras above the plane by the margin, normal within the tilt of the prior.
bool Plausible(const Plane& plane, const FloorSamples& s, const Vector3d& up, double cos_max_tilt,
               double min_height_m) {
  if (plane.n.dot(up) < cos_max_tilt) return false;
  for (const Vector3d& c : s.camera_centres_world) {
    if (plane.distance(c) < min_height_m) return false;
  }
  return true;
}

// Least-squares plane through the inliers (smallest principal axis), oriented along `up`.
Plane Refine(const std::vector<Vector3d>& pts, const Plane& plane, double thr, const Vector3d& up) {
  Vector3d centroid = Vector3d::Zero();
  int n = 0;
  for (const Vector3d& p : pts) {
    if (std::abs(plane.distance(p)) <= thr) {
      centroid += p;
      ++n;
    }
  }
  if (n < 3) return plane;
  centroid /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : pts) {
    if (std::abs(plane.distance(p)) <= thr) cov += (p - centroid) * (p - centroid).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Plane out;
  out.n = es.eigenvectors().col(0).normalized();
  if (out.n.dot(up) < 0.0) out.n = -out.n;
  out.d = -out.n.dot(centroid);
  return out;
}

Isometry3d Fallback(const FloorSamples& s, const Vector3d& up) {
  if (s.points_world.empty() || up.norm() < 1e-9) return Isometry3d::Identity();
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(up, Vector3d::UnitZ()).toRotationMatrix();
  std::vector<double> z;
  z.reserve(s.points_world.size());
  for (const Vector3d& p : s.points_world) z.push_back((T.linear() * p).z());
  const std::size_t k = z.size() / 50;
  std::nth_element(z.begin(), z.begin() + k, z.end());
  T.translation() = Vector3d(0.0, 0.0, -z[k]);
  return T;
}

}  // namespace

Status FloorFitConfig::validate() const {
  if (num_frames < 1) return Status::Error("floor fit: num_frames must be >= 1");
  if (frame_stride < 1) return Status::Error("floor fit: frame_stride must be >= 1");
  if (pixel_stride < 1) return Status::Error("floor fit: pixel_stride must be >= 1");
  if (!(min_depth_m >= 0.0) || !(max_depth_m > min_depth_m)) {
    return Status::Error("floor fit: need 0 <= min_depth_m < max_depth_m");
  }
  if (iterations < 1) return Status::Error("floor fit: iterations must be >= 1");
  if (!(inlier_distance_m > 0.0)) return Status::Error("floor fit: inlier_distance_m must be > 0");
  if (!(max_tilt_deg > 0.0 && max_tilt_deg <= 90.0)) {
    return Status::Error("floor fit: max_tilt_deg must be in (0, 90]");
  }
  if (!(min_camera_height_m >= 0.0))
    return Status::Error("floor fit: min_camera_height_m must be >= 0");
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0)) {
    return Status::Error("floor fit: min_inlier_fraction must be in [0, 1]");
  }
  if (min_inliers < 3) return Status::Error("floor fit: min_inliers must be >= 3");
  return Status::Ok();
}

bool FloorSamples::add(const RgbdFrame& frame, const PinholeCamera& camera,
                       const FloorFitConfig& config) {
  if (!frame.has_pose || frame.depth_m.type() != CV_32FC1) return false;
  const Isometry3d& T = frame.T_world_camera;
  for (int v = config.pixel_stride / 2; v < frame.depth_m.rows; v += config.pixel_stride) {
    const float* row = frame.depth_m.ptr<float>(v);
    for (int u = config.pixel_stride / 2; u < frame.depth_m.cols; u += config.pixel_stride) {
      const double z = row[u];
      if (!(z >= config.min_depth_m && z <= config.max_depth_m)) continue;
      points_world.push_back(T * camera.backProject(u, v, z));
    }
  }
  camera_centres_world.push_back(T.translation());
  up_sum_world += -T.linear().col(1);
  ++frames;
  return true;
}

Isometry3d MapFromPlane(const Vector3d& normal_world, double offset_m) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond::FromTwoVectors(normal_world, Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Vector3d(0.0, 0.0, offset_m);
  return T;
}

FloorFit FitFloor(const FloorSamples& s, const FloorFitConfig& config) {
  FloorFit fit;
  fit.points = static_cast<int>(s.points_world.size());
  const Vector3d up = s.up_sum_world.norm() > 1e-9 ? s.up_sum_world.normalized() : Vector3d::Zero();
  fit.T_map_world = Fallback(s, up);
  int needed = config.min_inliers;
  if (s.frames == 0 || fit.points < needed) {
    std::ostringstream ss;
    ss << "no floor: " << fit.points << " points from " << s.frames << " posed frames, " << needed
       << " inliers needed";
    fit.message = ss.str();
    return fit;
  }
  const double cos_max_tilt = std::cos(config.max_tilt_deg * kPi / 180.0);
  const double thr = config.inlier_distance_m;
  const auto& pts = s.points_world;
  // Candidates are drawn from the points lower than every camera by min_camera_height_m along the
  // prior: a horizontal camera sees mostly walls and ceiling, and a floor that is a tenth of the
  // points would rarely give three floor points in a row.
  double lowest_camera = std::numeric_limits<double>::infinity();
  for (const Vector3d& c : s.camera_centres_world)
    lowest_camera = std::min(lowest_camera, up.dot(c));
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (up.dot(pts[i]) < lowest_camera - config.min_camera_height_m) pool.push_back(i);
  }
  needed = std::max(needed, static_cast<int>(std::ceil(config.min_inlier_fraction * pool.size())));
  if (pool.size() < static_cast<std::size_t>(needed)) {
    fit.message = "no floor: " + std::to_string(pool.size()) + " of " + std::to_string(fit.points) +
                  " points lie below the cameras, " + std::to_string(needed) + " inliers needed";
    return fit;
  }
  std::mt19937 rng(config.seed);
  std::uniform_int_distribution<std::size_t> pick_pool(0, pool.size() - 1);
  // Every other candidate takes its second and third points near the first in the pool's order
  // (the same frame, nearby image rows): a floor that is a tenth of the pool gives three floor
  // points in a row once in a thousand global draws, but often in a local one.
  const long window = std::min<long>(static_cast<long>(pool.size()) - 1, kLocalWindow);
  std::uniform_int_distribution<long> pick_near(-window, window);
  auto near = [&](std::size_t i) {
    const long j = std::clamp<long>(static_cast<long>(i) + pick_near(rng), 0,
                                    static_cast<long>(pool.size()) - 1);
    return pool[j];
  };
  // Candidates are scored on an even subset of the points (refined on all of them).
  const std::size_t step = (pts.size() + kMaxScoredPoints - 1) / kMaxScoredPoints;
  // A floor is the lowest large horizontal plane: a candidate with enough inliers and next to
  // nothing below it wins over any with much below it (a large table top in front of level
  // cameras can have more inliers than the floor seen beyond it), else the best score does.
  Plane best, best_lowest;
  long best_score = std::numeric_limits<long>::min(), best_lowest_score = best_score;
  const long needed_scored = static_cast<long>(needed / step);
  int plausible = 0;
  for (int it = 0; it < config.iterations; ++it) {
    const std::size_t ia = pick_pool(rng);
    const bool local = it % 2 == 1;
    const Vector3d& a = pts[pool[ia]];
    const Vector3d& b = pts[local ? near(ia) : pool[pick_pool(rng)]];
    const Vector3d& c = pts[local ? near(ia) : pool[pick_pool(rng)]];
    // Three points too close together give a normal of noise.
    if ((b - a).norm() < kMinSpreadM || (c - a).norm() < kMinSpreadM ||
        (c - b).norm() < kMinSpreadM) {
      continue;
    }
    Plane p;
    p.n = (b - a).cross(c - a);
    if (p.n.norm() < 1e-9) continue;
    p.n.normalize();
    if (p.n.dot(up) < 0.0) p.n = -p.n;
    p.d = -p.n.dot(a);
    if (!Plausible(p, s, up, cos_max_tilt, config.min_camera_height_m)) continue;
    ++plausible;
    long inliers = 0, below = 0;
    for (std::size_t i = 0; i < pts.size(); i += step) {
      const double dist = p.distance(pts[i]);
      if (std::abs(dist) <= thr) {
        ++inliers;
      } else if (dist < -3.0 * thr) {
        ++below;
      }
    }
    if (inliers - below > best_score) {
      best_score = inliers - below;
      best = p;
    }
    if (inliers >= needed_scored && below <= kMaxBelowShare * inliers &&
        inliers - below > best_lowest_score) {
      best_lowest_score = inliers - below;
      best_lowest = p;
    }
  }
  if (plausible == 0) {
    fit.message = "no floor: no plane within " + std::to_string(config.max_tilt_deg) +
                  " deg of the cameras' up lies below every camera (" + std::to_string(fit.points) +
                  " points)";
    return fit;
  }
  if (best_lowest_score > std::numeric_limits<long>::min()) best = best_lowest;
  Plane refined = Refine(pts, best, thr, up);
  refined = Refine(pts, refined, thr, up);
  if (!Plausible(refined, s, up, cos_max_tilt, config.min_camera_height_m)) refined = best;
  double sq = 0.0;
  for (const Vector3d& q : pts) {
    const double dist = refined.distance(q);
    if (std::abs(dist) <= thr) {
      ++fit.inliers;
      sq += dist * dist;
    } else if (dist < -3.0 * thr) {
      ++fit.below;
    }
  }
  fit.normal_world = refined.n;
  fit.offset_m = refined.d;
  fit.tilt_deg = std::acos(std::clamp(refined.n.dot(up), -1.0, 1.0)) * 180.0 / kPi;
  fit.rms_m = fit.inliers > 0 ? std::sqrt(sq / fit.inliers) : 0.0;
  std::ostringstream ss;
  if (fit.inliers < needed) {
    ss << "no floor: the best plane has " << fit.inliers << " inliers of " << fit.points
       << " points (" << pool.size() << " below the cameras), " << needed << " needed ("
       << plausible << " plausible candidates)";
    fit.message = ss.str();
    return fit;
  }
  fit.found = true;
  fit.T_map_world = MapFromPlane(refined.n, refined.d);
  ss << "floor found: " << fit.inliers << " of " << fit.points << " points within " << thr
     << " m (rms " << fit.rms_m << " m, " << fit.below << " points below it), tilt " << fit.tilt_deg
     << " deg from the cameras' up";
  fit.message = ss.str();
  return fit;
}

}  // namespace asu::recordings
