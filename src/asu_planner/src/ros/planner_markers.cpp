#include "asu_planner/ros/planner_markers.h"

#include <algorithm>
#include <cmath>

namespace asu::planner::ros_conv {

namespace {

visualization_msgs::Marker Make(const std_msgs::Header& header, const std::string& ns, int id,
                                int type) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0;
  return m;
}

geometry_msgs::Point Point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

std_msgs::ColorRGBA Heat(double t) {  // t in [0, 1]: blue -> red
  std_msgs::ColorRGBA c;
  t = std::clamp(t, 0.0, 1.0);
  c.r = static_cast<float>(t);
  c.g = static_cast<float>(1.0 - std::abs(2.0 * t - 1.0));
  c.b = static_cast<float>(1.0 - t);
  c.a = 0.6f;
  return c;
}

}  // namespace

void ToMarkers(const ExplorationPlanner& planner, const std_msgs::Header& header,
               visualization_msgs::MarkerArray* markers) {
  markers->markers.clear();
  visualization_msgs::Marker clear;
  clear.header = header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers->markers.push_back(clear);
  const double z_cam = planner.field().config().camera_height_m;

  if (const auto& t = planner.target()) {
    visualization_msgs::Marker m = Make(header, "nbv", 0, visualization_msgs::Marker::ARROW);
    m.points = {Point(t->x_m, t->y_m, z_cam),
                Point(t->x_m + 0.6 * std::cos(t->azimuth_rad), t->y_m + 0.6 * std::sin(t->azimuth_rad), z_cam)};
    m.scale.x = 0.06;
    m.scale.y = 0.12;
    m.scale.z = 0.12;
    m.color.r = 1.0;
    m.color.g = 0.2;
    markers->markers.push_back(m);
  }
  const LatticePlan& plan = planner.plan();
  if (!plan.poses.empty()) {
    visualization_msgs::Marker line = Make(header, "path", 0, visualization_msgs::Marker::LINE_STRIP);
    line.scale.x = 0.04;
    line.color.g = 0.8;
    line.color.b = 0.2;
    visualization_msgs::Marker cams = Make(header, "camera", 0, visualization_msgs::Marker::LINE_LIST);
    cams.scale.x = 0.02;
    cams.color.r = 0.9;
    cams.color.g = 0.9;
    for (const LatticePose& p : plan.poses) {
      line.points.push_back(Point(p.x_m, p.y_m, 0.05));
      cams.points.push_back(Point(p.x_m, p.y_m, z_cam));
      cams.points.push_back(Point(p.x_m + 0.3 * std::cos(p.azimuth_rad),
                                  p.y_m + 0.3 * std::sin(p.azimuth_rad), z_cam));
    }
    markers->markers.push_back(line);
    markers->markers.push_back(cams);
  }
  const ViewScoringField& field = planner.field();
  const double best = std::max(planner.fieldScoreMax(), 1e-9);
  visualization_msgs::Marker cubes = Make(header, "vsf", 0, visualization_msgs::Marker::CUBE_LIST);
  const double s = field.config().cell_m;
  cubes.scale.x = 0.9 * s;
  cubes.scale.y = 0.9 * s;
  cubes.scale.z = 0.02;
  for (const PositionIndex& p : field.positions()) {
    const Eigen::Vector2d c = field.centerOf(p);
    const double d = planner.travel().distanceM(c.x(), c.y());
    double top = 0.0;
    for (int b = 0; b < field.config().azimuth_bins; ++b) {
      top = std::max(top, field.score(field.gain(p, b), d));
    }
    cubes.points.push_back(Point(c.x(), c.y(), 0.01));
    cubes.colors.push_back(Heat(top / best));
  }
  if (!cubes.points.empty()) markers->markers.push_back(cubes);
  int id = 0;
  for (const Eigen::Vector2d& b : planner.selector().blacklisted()) {
    visualization_msgs::Marker m = Make(header, "blacklist", id++, visualization_msgs::Marker::SPHERE);
    m.pose.position = Point(b.x(), b.y(), 0.3);
    m.scale.x = m.scale.y = m.scale.z = 0.3;
    m.color.r = 0.2;
    m.color.g = 0.2;
    m.color.b = 0.2;
    m.color.a = 0.7;
    markers->markers.push_back(m);
  }
}

}  // namespace asu::planner::ros_conv
