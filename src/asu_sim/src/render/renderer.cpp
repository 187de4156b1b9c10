#include "asu_sim/renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "span_rasterizer.h"
#include "surface_texture.h"

namespace asu::sim {

namespace ri = render_internal;

namespace {

// Small clusters make the frustum test of their bounding boxes tight for large meshes; primitives
// (a box is 12 triangles, a 16-segment cylinder 64) fill one or two.
constexpr std::uint32_t kMaxClusterTriangles = 32;
// Flat shading: ambient plus a headlight term, so faces at different angles to the view differ.
constexpr double kAmbient = 0.3;
constexpr double kHeadlight = 1.0 - kAmbient;

// A half-space n . p + d >= 0.
struct HalfSpace {
  Eigen::Vector3d n;
  double d;
  double eval(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

struct Cluster {
  Eigen::Vector3d min_map;
  Eigen::Vector3d max_map;
  std::uint32_t first;
  std::uint32_t count;
  int solid;  // index into Impl::solids, -1 when the part is not a convex solid (meshes)
};

// A primitive part (box, cylinder, sphere): a closed convex solid whose triangles were checked to
// be wound all the same way. Seen from outside, each of its back faces lies behind one of its
// own front faces, so skipping them changes no pixel and halves the work on boxes (walls, floor,
// furniture). Meshes stay two-sided: their winding is anyone's guess.
struct ConvexSolid {
  Isometry3d T_part_map;
  Eigen::Vector3d half_extent_m;  // the solid lies in this box of the part frame
  int winding;                    // +1: normals (v1 - v0) x (v2 - v0) point out, -1: in
};

// +1 when every triangle's normal points away from the centre, -1 when every one points towards
// it, 0 otherwise (degenerate triangles included).
int ConsistentWinding(const std::vector<WorldTriangle>& triangles, const Eigen::Vector3d& centre) {
  int outward = 0;
  int inward = 0;
  for (const WorldTriangle& w : triangles) {
    const Eigen::Vector3d a = w.v[0].cast<double>();
    const Eigen::Vector3d b = w.v[1].cast<double>();
    const Eigen::Vector3d c = w.v[2].cast<double>();
    const double side = (b - a).cross(c - a).dot((a + b + c) / 3.0 - centre);
    outward += side > 0.0;
    inward += side < 0.0;
  }
  const int n = static_cast<int>(triangles.size());
  if (n > 0 && outward == n) return 1;
  if (n > 0 && inward == n) return -1;
  return 0;
}

// Half extents of the box (part frame) that holds a primitive; abs() because a negative size
// mirrors the primitive rather than shrinking it.
Eigen::Vector3d HalfExtent(const Part& part) {
  const Eigen::Vector3d size = part.size_m.cwiseAbs();
  switch (part.shape) {
    case ShapeType::kBox:
      return 0.5 * size;
    case ShapeType::kCylinder:
      return Eigen::Vector3d(size.x(), size.x(), 0.5 * size.z());
    default:
      return Eigen::Vector3d::Constant(size.x());
  }
}

inline std::uint32_t PackLabel(ClassId class_id, InstanceId instance_id) {
  return static_cast<std::uint32_t>(class_id) | (static_cast<std::uint32_t>(instance_id) << 16);
}

inline std::uint32_t PackRgb(const Rgb& rgb, double intensity) {
  std::uint32_t packed = 0;
  for (int k = 0; k < 3; ++k) {
    const double c = std::min(255.0, std::round(rgb[k] * intensity));
    packed |= static_cast<std::uint32_t>(c) << (8 * k);
  }
  return packed;
}

bool IsFinite(const Eigen::Vector3f& v) { return v.allFinite(); }

}  // namespace

Status RenderConfig::validate() const {
  const Status camera_status = camera.validate();
  if (!camera_status.ok()) return Status::Error("camera." + camera_status.message());
  if (!std::isfinite(min_depth_m) || !(min_depth_m > 0.0)) {
    return Status::Error("min_depth_m must be positive and finite");
  }
  if (!std::isfinite(max_depth_m) || !(max_depth_m > min_depth_m)) {
    return Status::Error("max_depth_m must be finite and greater than min_depth_m");
  }
  if (!std::isfinite(near_clip_m) || !(near_clip_m > 0.0) || near_clip_m > min_depth_m) {
    return Status::Error("near_clip_m must be in (0, min_depth_m]");
  }
  if (round_segments < 3 || round_segments > 1024) {
    return Status::Error("round_segments must be in [3, 1024]");
  }
  const Status noise_status = noise.validate();
  if (!noise_status.ok()) return Status::Error("noise." + noise_status.message());
  return Status::Ok();
}

struct Renderer::Impl {
  Impl(const Scene& scene, const RenderConfig& render_config)
      : config(render_config), valid(render_config.validate().ok()), noise(render_config.noise) {
    build(scene);
  }

  void build(const Scene& scene);
  void render(const Isometry3d& T_map_optical, RenderedFrame* frame);
  int backFaceSign(const Cluster& cluster, const Eigen::Vector3d& camera_map) const;
  void drawTriangle(std::uint32_t t, const Eigen::Matrix3d& R_optical_map,
                    const Eigen::Vector3d& t_optical_map, int back_face_sign,
                    const ri::RasterTarget& target);
  void resolve(const Isometry3d& T_map_optical, RenderedFrame* frame);

  RenderConfig config;
  bool valid;
  DepthNoise noise;

  // Scene, fixed after construction. Triangle t has vertices 3t..3t+2; index num_triangles is
  // the "nothing" sentinel (label 0, black) so that the resolve pass needs no branch.
  std::vector<Eigen::Vector3f> vertices_map;
  std::vector<std::uint32_t> labels;
  std::vector<Rgb> base_rgb;
  std::vector<std::uint32_t> texture_ref;  // per triangle + sentinel, see TextureRef()
  std::vector<ri::TextureRecord> textures;
  std::vector<Cluster> clusters;
  std::vector<ConvexSolid> solids;
  std::uint32_t num_triangles = 0;
  // How far the near plane reaches from the camera centre (along the image corner rays): a
  // solid further away than this cannot have a front face cut open by near clipping.
  double near_reach_m = 0.0;

  // Per frame, kept to avoid allocations.
  std::vector<std::uint32_t> shaded_rgb;  // R | G << 8 | B << 16, per triangle + sentinel
  std::vector<float> intensity;           // the shading factor of each drawn triangle
  // Per textured part, this frame: the part frame from the optical frame.
  std::vector<Eigen::Matrix3f> R_part_optical;
  std::vector<Eigen::Vector3f> t_part_optical;
  // The pixel rays (x / z, y / z in the optical frame) of each image column and row.
  std::vector<float> ray_x, ray_y;
  std::vector<float> inv_depth;
  std::vector<std::uint32_t> tri_index;
  HalfSpace frustum_optical[5];
};

void Renderer::Impl::build(const Scene& scene) {
  std::vector<WorldTriangle> part_triangles;
  for (const SceneObject& object : scene.objects) {
    for (const Part& part : object.parts) {
      part_triangles.clear();
      AppendWorldTriangles(part, object.class_id, object.instance_id, config.round_segments,
                           &part_triangles);
      int solid = -1;
      const int winding = part.shape == ShapeType::kMesh
                              ? 0
                              : ConsistentWinding(part_triangles, part.T_map_part.translation());
      if (winding != 0) {
        solids.push_back(
            ConvexSolid{part.T_map_part.inverse(Eigen::Isometry), HalfExtent(part), winding});
        solid = static_cast<int>(solids.size()) - 1;
      }
      const bool textured =
          part.texture.pattern != TexturePattern::kNone && part.texture.scale_m > 0.0;
      if (textured) {
        const Isometry3d T_part_map = part.T_map_part.inverse(Eigen::Isometry);
        textures.push_back(ri::TextureRecord{
            part.texture, static_cast<float>(1.0 / part.texture.scale_m),
            T_part_map.linear().cast<float>(), T_part_map.translation().cast<float>()});
      }
      bool start_cluster = true;  // clusters never span two parts
      for (const WorldTriangle& w : part_triangles) {
        if (!IsFinite(w.v[0]) || !IsFinite(w.v[1]) || !IsFinite(w.v[2])) continue;
        if (start_cluster) {
          start_cluster = false;
          const Eigen::Vector3d inf =
              Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
          clusters.push_back(Cluster{inf, -inf, num_triangles, 0, solid});
        }
        Cluster& cluster = clusters.back();
        for (const Eigen::Vector3f& v : w.v) {
          vertices_map.push_back(v);
          cluster.min_map = cluster.min_map.cwiseMin(v.cast<double>());
          cluster.max_map = cluster.max_map.cwiseMax(v.cast<double>());
        }
        labels.push_back(PackLabel(w.class_id, w.instance_id));
        base_rgb.push_back(w.rgb);
        int face_axis = 0;
        if (textured) {
          const Eigen::Vector3f n =
              textures.back().R_part_map * (w.v[1] - w.v[0]).cross(w.v[2] - w.v[0]);
          n.cwiseAbs().maxCoeff(&face_axis);
        }
        texture_ref.push_back(textured ? ri::TextureRef(textures.size() - 1, face_axis) : 0u);
        ++num_triangles;
        if (++cluster.count == kMaxClusterTriangles) start_cluster = true;
      }
    }
  }
  labels.push_back(0);
  texture_ref.push_back(0);
  shaded_rgb.assign(num_triangles + 1, 0);
  intensity.assign(num_triangles + 1, 0.0f);
  R_part_optical.resize(textures.size());
  t_part_optical.resize(textures.size());
  for (int u = 0; u < config.camera.width_px; ++u) {
    ray_x.push_back(static_cast<float>((u - config.camera.cx_px) / config.camera.fx_px));
  }
  for (int v = 0; v < config.camera.height_px; ++v) {
    ray_y.push_back(static_cast<float>((v - config.camera.cy_px) / config.camera.fy_px));
  }

  // The image borders (pixel centres from -0.5 to size - 0.5) and the near plane, in the optical
  // frame, as half-spaces through the camera centre.
  const PinholeCamera& cam = config.camera;
  frustum_optical[0] = {{cam.fx_px, 0.0, cam.cx_px + 0.5}, 0.0};
  frustum_optical[1] = {{-cam.fx_px, 0.0, cam.width_px - 0.5 - cam.cx_px}, 0.0};
  frustum_optical[2] = {{0.0, cam.fy_px, cam.cy_px + 0.5}, 0.0};
  frustum_optical[3] = {{0.0, -cam.fy_px, cam.height_px - 0.5 - cam.cy_px}, 0.0};
  frustum_optical[4] = {{0.0, 0.0, 1.0}, -config.near_clip_m};
  const double tan_x = std::max(cam.cx_px + 0.5, cam.width_px - 0.5 - cam.cx_px) / cam.fx_px;
  const double tan_y = std::max(cam.cy_px + 0.5, cam.height_px - 0.5 - cam.cy_px) / cam.fy_px;
  near_reach_m = config.near_clip_m * std::sqrt(1.0 + tan_x * tan_x + tan_y * tan_y);
}

// The sign of n . v0 (optical frame, n = (v1 - v0) x (v2 - v0)) of the triangles that can be
// skipped, or 0 when all must be drawn: meshes, and solids the camera is inside of or so close
// to that near clipping could open a front face.
int Renderer::Impl::backFaceSign(const Cluster& cluster, const Eigen::Vector3d& camera_map) const {
  if (cluster.solid < 0) return 0;
  const ConvexSolid& solid = solids[cluster.solid];
  const Eigen::Vector3d camera_part = solid.T_part_map * camera_map;
  if (!((camera_part.cwiseAbs() - solid.half_extent_m).maxCoeff() > near_reach_m)) return 0;
  // An outward normal of a back face points away from the camera: n . v0 > 0.
  return solid.winding;
}

void Renderer::Impl::render(const Isometry3d& T_map_optical, RenderedFrame* frame) {
  const int width = valid ? config.camera.width_px : 0;
  const int height = valid ? config.camera.height_px : 0;
  const std::size_t num_pixels = static_cast<std::size_t>(width) * height;
  frame->width_px = width;
  frame->height_px = height;
  frame->rgb.resize(3 * num_pixels);
  frame->depth_m.resize(num_pixels);
  frame->class_id.resize(num_pixels);
  frame->instance_id.resize(num_pixels);
  if (num_pixels == 0) return;
  inv_depth.assign(num_pixels, 0.0f);
  tri_index.assign(num_pixels, num_triangles);
  const ri::RasterTarget target{width, height, inv_depth.data(), tri_index.data()};

  const Isometry3d T_optical_map = T_map_optical.inverse(Eigen::Isometry);
  const Eigen::Matrix3d R_optical_map = T_optical_map.linear();
  const Eigen::Vector3d t_optical_map = T_optical_map.translation();
  // n_o . p_o + d = (R^T n_o) . p_map + (n_o . t + d).
  HalfSpace frustum_map[5];
  for (int k = 0; k < 5; ++k) {
    frustum_map[k].n = R_optical_map.transpose() * frustum_optical[k].n;
    frustum_map[k].d = frustum_optical[k].n.dot(t_optical_map) + frustum_optical[k].d;
  }

  for (const Cluster& cluster : clusters) {
    bool outside = false;
    for (const HalfSpace& h : frustum_map) {
      // The box corner furthest along the normal: if even it is outside, the box is.
      const Eigen::Vector3d corner = (h.n.array() > 0.0).select(cluster.max_map, cluster.min_map);
      if (h.eval(corner) < 0.0) {
        outside = true;
        break;
      }
    }
    if (outside) continue;
    const int back_face_sign = backFaceSign(cluster, T_map_optical.translation());
    for (std::uint32_t t = cluster.first; t < cluster.first + cluster.count; ++t) {
      drawTriangle(t, R_optical_map, t_optical_map, back_face_sign, target);
    }
  }
  resolve(T_map_optical, frame);
  noise.apply(&frame->depth_m);
}

void Renderer::Impl::drawTriangle(std::uint32_t t, const Eigen::Matrix3d& R_optical_map,
                                  const Eigen::Vector3d& t_optical_map, int back_face_sign,
                                  const ri::RasterTarget& target) {
  Eigen::Vector3d v[3];
  for (int k = 0; k < 3; ++k) {
    v[k] = R_optical_map * vertices_map[3 * t + k].cast<double>() + t_optical_map;
  }
  for (const HalfSpace& h : frustum_optical) {
    if (h.eval(v[0]) < 0.0 && h.eval(v[1]) < 0.0 && h.eval(v[2]) < 0.0) return;
  }
  Eigen::Vector3d normal = (v[1] - v[0]).cross(v[2] - v[0]);
  const double area2 = normal.norm();
  if (!(area2 > 1e-20)) return;  // degenerate
  normal /= area2;
  // Distance of the triangle's plane from the camera centre; ~0 means the plane contains the
  // viewing rays, so the triangle projects to a line and covers nothing.
  const double plane_dist_m = normal.dot(v[0]);
  if (!(std::abs(plane_dist_m) > 1e-9)) return;
  if (back_face_sign * plane_dist_m > 0.0) return;

  // On the pixel ray z * ((u - cx) / fx, (v - cy) / fy, 1), the plane n . p = dist gives
  // 1/z = (n . ray) / dist: affine in (u, v), exact whatever the clipping does.
  const PinholeCamera& cam = config.camera;
  ri::InvDepthPlane plane;
  plane.a = normal.x() / (cam.fx_px * plane_dist_m);
  plane.b = normal.y() / (cam.fy_px * plane_dist_m);
  plane.c = (normal.z() - normal.x() * cam.cx_px / cam.fx_px - normal.y() * cam.cy_px / cam.fy_px) /
            plane_dist_m;

  // Sutherland-Hodgman against z >= near. The crossing point of an edge is always computed from
  // its front end towards its back end, so triangles sharing the edge get the same point.
  const double near_m = config.near_clip_m;
  Eigen::Vector3d poly[4];
  int poly_size = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& a = v[k];
    const Eigen::Vector3d& b = v[(k + 1) % 3];
    const bool a_in = a.z() >= near_m;
    const bool b_in = b.z() >= near_m;
    if (a_in) poly[poly_size++] = a;
    if (a_in != b_in) {
      const Eigen::Vector3d& front = a_in ? a : b;
      const Eigen::Vector3d& back = a_in ? b : a;
      const double s = (near_m - front.z()) / (back.z() - front.z());
      poly[poly_size] = front + s * (back - front);
      poly[poly_size].z() = near_m;
      ++poly_size;
    }
  }
  if (poly_size < 3) return;

  ri::ScreenPoint screen[4];
  double w_lo = std::numeric_limits<double>::infinity();
  double w_hi = 0.0;
  for (int k = 0; k < poly_size; ++k) {
    const double inv_z = 1.0 / poly[k].z();
    screen[k] = {cam.fx_px * poly[k].x() * inv_z + cam.cx_px,
                 cam.fy_px * poly[k].y() * inv_z + cam.cy_px};
    w_lo = std::min(w_lo, inv_z);
    w_hi = std::max(w_hi, inv_z);
  }
  plane.lo = static_cast<float>(w_lo);
  plane.hi = static_cast<float>(w_hi);

  // A headlight along the optical axis: the same for every triangle of a plane, so tessellated
  // flat surfaces shade evenly.
  const double shade = kAmbient + kHeadlight * std::abs(normal.z());
  shaded_rgb[t] = PackRgb(base_rgb[t], shade);
  intensity[t] = static_cast<float>(shade);

  ri::RasterizeTriangle(screen, plane, t, target);
  if (poly_size == 4) {
    const ri::ScreenPoint second[3] = {screen[0], screen[2], screen[3]};
    ri::RasterizeTriangle(second, plane, t, target);
  }
}

void Renderer::Impl::resolve(const Isometry3d& T_map_optical, RenderedFrame* frame) {
  const Eigen::Matrix3f R_map_optical = T_map_optical.linear().cast<float>();
  for (std::size_t k = 0; k < textures.size(); ++k) {
    R_part_optical[k] = textures[k].R_part_map * R_map_optical;
    t_part_optical[k] = textures[k].R_part_map * T_map_optical.translation().cast<float>() +
                        textures[k].t_part_map;
  }
  const std::size_t num_pixels = inv_depth.size();
  const float min_depth_m = static_cast<float>(config.min_depth_m);
  const float max_depth_m = static_cast<float>(config.max_depth_m);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // REP-118: beyond the range (or nothing seen: 1/z = 0) is +inf, "too far"; too close is NaN.
  const float* __restrict w = inv_depth.data();
  float* __restrict depth_m = frame->depth_m.data();
  for (std::size_t i = 0; i < num_pixels; ++i) {
    const float z = 1.0f / w[i];
    depth_m[i] = z > max_depth_m ? inf : (z >= min_depth_m ? z : nan);
  }

  const std::uint32_t* __restrict tri = tri_index.data();
  const std::uint32_t* __restrict label = labels.data();
  const std::uint32_t* __restrict color = shaded_rgb.data();
  std::uint16_t* __restrict class_id = frame->class_id.data();
  std::uint16_t* __restrict instance_id = frame->instance_id.data();
  std::uint8_t* __restrict rgb = frame->rgb.data();
  const std::uint32_t* __restrict tex = texture_ref.data();
  const int width = frame->width_px;
  const int height = frame->height_px;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      const std::uint32_t t = tri[i];
      const std::uint32_t l = label[t];
      const std::uint32_t ref = tex[t];
      std::uint32_t c = color[t];
      if (ref != 0) {
        const std::size_t k = (ref >> 2) - 1;
        const Eigen::Vector3f p_optical(ray_x[u], ray_y[v], 1.0f);
        c = ri::TexturedRgb(textures[k], R_part_optical[k], t_part_optical[k],
                            static_cast<int>(ref & 3u), base_rgb[t], intensity[t],
                            p_optical / w[i]);
      }
      class_id[i] = static_cast<std::uint16_t>(l);
      instance_id[i] = static_cast<std::uint16_t>(l >> 16);
      rgb[3 * i] = static_cast<std::uint8_t>(c);
      rgb[3 * i + 1] = static_cast<std::uint8_t>(c >> 8);
      rgb[3 * i + 2] = static_cast<std::uint8_t>(c >> 16);
    }
  }
}

Renderer::Renderer(const Scene& scene, const RenderConfig& config)
    : impl_(std::make_unique<Impl>(scene, config)) {
  assert(impl_->valid && "RenderConfig::validate() failed");
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::render(const Isometry3d& T_map_optical, RenderedFrame* frame) {
  impl_->render(T_map_optical, frame);
}

void Renderer::reseedNoise(std::uint64_t seed) {
  impl_->noise.reseed(seed);
  impl_->config.noise.seed = seed;
}

const RenderConfig& Renderer::config() const { return impl_->config; }

std::size_t Renderer::numTriangles() const { return impl_->num_triangles; }

}  // namespace asu::sim
