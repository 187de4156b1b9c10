// Geometry of rendered frames against an exact ray caster: depth along the optical axis, labels,
// near-plane clipping, the depth range, and crack-free coverage of tessellated surfaces.
#include "asu_sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "box_ray_caster.h"

namespace asu::sim {
namespace {

using testing::BoxObject;
using testing::CameraPose;
using testing::CheckAgainstRayCaster;
using testing::FrameCheck;

const ClassId kWall = ToId(SemanticClass::kWall);
const ClassId kFloor = ToId(SemanticClass::kFloor);
const ClassId kChair = ToId(SemanticClass::kChair);
const ClassId kTable = ToId(SemanticClass::kTable);

RenderConfig NoiseFree() {
  RenderConfig config;
  config.noise.model = DepthNoiseModel::kNone;
  return config;
}

std::size_t Index(const RenderedFrame& frame, int u, int v) {
  return static_cast<std::size_t>(v) * frame.width_px + u;
}

TEST(RendererTest, BoxFaceDepthIsAxialDistanceAndOutsideIsEmpty) {
  Scene scene;
  // Front face at x = 2.5, spanning y in [-1, 1] and z in [0.5, 1.5]: seen from (0, 0, 1) it
  // covers u in [109.5, 529.5] and v in [134.5, 344.5].
  scene.objects.push_back(BoxObject(7, kTable, Vector3d(3.0, 0.0, 1.0), Vector3d(1.0, 2.0, 1.0)));
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  const Isometry3d T_map_optical = CameraPose(Vector3d(0.0, 0.0, 1.0));
  RenderedFrame frame;
  renderer.render(T_map_optical, &frame);
  ASSERT_EQ(frame.width_px, 640);
  ASSERT_EQ(frame.height_px, 480);
  ASSERT_EQ(frame.depth_m.size(), 640u * 480u);
  ASSERT_EQ(frame.rgb.size(), 3u * 640u * 480u);

  int inside = 0;
  double max_error_m = 0.0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const std::size_t i = Index(frame, u, v);
      if (u >= 110 && u <= 529 && v >= 135 && v <= 344) {
        ++inside;
        ASSERT_EQ(frame.instance_id[i], 7) << u << "," << v;
        ASSERT_EQ(frame.class_id[i], kTable) << u << "," << v;
        max_error_m = std::max(max_error_m, std::abs(frame.depth_m[i] - 2.5));
      } else if (u < 109 || u > 530 || v < 134 || v > 345) {
        ASSERT_EQ(frame.depth_m[i], INFINITY) << u << "," << v;  // nothing seen: "too far"
        ASSERT_EQ(frame.class_id[i], 0) << u << "," << v;
        ASSERT_EQ(frame.instance_id[i], 0) << u << "," << v;
      }
    }
  }
  EXPECT_EQ(inside, 420 * 210);
  EXPECT_LT(max_error_m, 1e-3);
  // A corner pixel: the ray is 2.5 * sqrt(1 + 0.4^2 + 0.2^2) = 2.74 m long, the depth is z.
  EXPECT_NEAR(frame.depth_m[Index(frame, 110, 135)], 2.5, 1e-3);

  const FrameCheck check = CheckAgainstRayCaster(scene, config, T_map_optical, frame);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_LT(check.skipped, 3000);
}

TEST(RendererTest, LabelsAndInstancesFollowTheObjects) {
  Scene scene;
  scene.objects.push_back(
      BoxObject(3, kChair, Vector3d(3.0, 0.8, 1.0), Vector3d(0.6, 1.0, 1.2), {{250, 30, 30}}));
  scene.objects.push_back(
      BoxObject(9, kTable, Vector3d(3.5, -0.8, 0.8), Vector3d(0.8, 1.2, 0.9), {{30, 30, 250}}));
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  const Isometry3d T_map_optical = CameraPose(Vector3d(0.0, 0.0, 1.0), 0.05, 0.02);
  RenderedFrame frame;
  renderer.render(T_map_optical, &frame);

  const FrameCheck check = CheckAgainstRayCaster(scene, config, T_map_optical, frame);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_GT(check.seen, 40000);

  // The chair (map +y) is on the left of the image, the table on the right; colours follow.
  int chair = 0;
  int table = 0;
  for (std::size_t i = 0; i < frame.instance_id.size(); ++i) {
    const int u = static_cast<int>(i % frame.width_px);
    const std::uint8_t* rgb = &frame.rgb[3 * i];
    if (frame.instance_id[i] == 3) {
      ++chair;
      EXPECT_LT(u, 320);
      EXPECT_EQ(frame.class_id[i], kChair);
      EXPECT_GT(rgb[0], rgb[2]);
    } else if (frame.instance_id[i] == 9) {
      ++table;
      EXPECT_GE(u, 320);
      EXPECT_EQ(frame.class_id[i], kTable);
      EXPECT_GT(rgb[2], rgb[0]);
    }
  }
  EXPECT_GT(chair, 20000);
  EXPECT_GT(table, 20000);
}

TEST(RendererTest, FloorAndWallPassingBehindTheCameraAreClippedCleanly) {
  Scene scene;
  // A floor slab with its top at z = 0 and a wall whose inner face is at y = 1, both reaching
  // 10 m behind the camera.
  scene.objects.push_back(BoxObject(1, kFloor, Vector3d(0.0, 0.0, -0.05), Vector3d(20, 20, 0.1)));
  scene.objects.push_back(BoxObject(2, kWall, Vector3d(0.0, 1.05, 1.3), Vector3d(20, 0.1, 2.6)));
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  RenderedFrame frame;
  for (const Isometry3d& T_map_optical :
       {CameraPose(Vector3d(0.0, 0.0, 1.0)), CameraPose(Vector3d(0.0, 0.0, 1.0), 0.6, 0.3, 0.1),
        CameraPose(Vector3d(0.0, 0.7, 0.4), 1.0, 0.3)}) {
    renderer.render(T_map_optical, &frame);
    const FrameCheck check = CheckAgainstRayCaster(scene, config, T_map_optical, frame);
    EXPECT_EQ(check.mismatches, 0);
    EXPECT_GT(check.seen, 100000);
    EXPECT_GT(check.valid_depth, 40000);
    EXPECT_LT(check.max_depth_error_m, 1e-3);
  }
  // Head-on view: floor row v sees depth fy / (v - cy) (the camera is 1 m above the floor).
  const Isometry3d T_level = CameraPose(Vector3d(0.0, 0.0, 1.0));
  renderer.render(T_level, &frame);
  for (int v = 360; v < 480; ++v) {
    EXPECT_NEAR(frame.depth_m[Index(frame, 600, v)], 525.0 / (v - 239.5), 1e-3) << v;
    EXPECT_EQ(frame.class_id[Index(frame, 600, v)], kFloor);
  }
}

TEST(RendererTest, CameraInsideABoxOrTooCloseToItSeesTheFarSide) {
  Scene scene;
  // A room modelled as one closed box: from inside only its back faces are visible.
  scene.objects.push_back(BoxObject(4, kWall, Vector3d(0.0, 0.0, 1.5), Vector3d(6, 6, 3)));
  // A box whose front face is 3 cm from the camera, closer than the near plane.
  scene.objects.push_back(BoxObject(5, kTable, Vector3d(5.0, 2.0, 1.0), Vector3d(1.94, 2, 1)));
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  RenderedFrame frame;
  const Isometry3d inside = CameraPose(Vector3d(1.0, 0.5, 1.2), 0.3, -0.1);
  renderer.render(inside, &frame);
  FrameCheck check = CheckAgainstRayCaster(scene, config, inside, frame);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_GT(check.seen, 300000);

  const Isometry3d near_face = CameraPose(Vector3d(4.0, 2.0, 1.0));
  renderer.render(near_face, &frame);
  check = CheckAgainstRayCaster(scene, config, near_face, frame);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_EQ(frame.instance_id[Index(frame, 320, 240)], 5);
  EXPECT_NEAR(frame.depth_m[Index(frame, 320, 240)], 1.97, 1e-3);
}

TEST(RendererTest, OutOfRangeDepthIsNanButLabelled) {
  Scene scene;
  scene.objects.push_back(
      BoxObject(1, kChair, Vector3d(0.375, 0.15, 1.0), Vector3d(0.15, 0.2, 0.2)));  // at 0.3 m
  scene.objects.push_back(
      BoxObject(2, kTable, Vector3d(6.25, -1.5, 1.0), Vector3d(0.5, 1.0, 1.0)));  // at 6 m
  scene.objects.push_back(
      BoxObject(3, kWall, Vector3d(4.44, -0.4, 1.0), Vector3d(0.08, 0.4, 0.4)));  // at 4.4 m
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  const Isometry3d T_map_optical = CameraPose(Vector3d(0.0, 0.0, 1.0));
  RenderedFrame frame;
  renderer.render(T_map_optical, &frame);

  int counts[4] = {0, 0, 0, 0};
  int valid[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    const int id = frame.instance_id[i];
    ASSERT_LT(id, 4);
    ++counts[id];
    if (std::isfinite(frame.depth_m[i])) ++valid[id];
  }
  EXPECT_GT(counts[1], 20000);
  EXPECT_EQ(valid[1], 0);
  EXPECT_GT(counts[2], 5000);
  EXPECT_EQ(valid[2], 0);
  EXPECT_GT(counts[3], 1000);
  EXPECT_EQ(valid[3], counts[3]);
  EXPECT_EQ(valid[0], 0);
  EXPECT_EQ(CheckAgainstRayCaster(scene, config, T_map_optical, frame).mismatches, 0);
}

// A wall as a mesh of many small triangles on an irregular grid, with the diagonals of
// neighbouring cells in alternating directions.
SceneObject TessellatedWall(double half_width_m, double half_height_m, int cols, int rows) {
  auto mesh = std::make_shared<TriangleMesh>();
  for (int r = 0; r <= rows; ++r) {
    for (int c = 0; c <= cols; ++c) {
      const double jitter_y = (c > 0 && c < cols) ? 0.3 * std::sin(1.7 * c + 0.3 * r) : 0.0;
      const double jitter_z = (r > 0 && r < rows) ? 0.3 * std::cos(2.3 * r + 0.5 * c) : 0.0;
      mesh->vertices.emplace_back(0.0f, half_width_m * (2.0 * (c + jitter_y) / cols - 1.0),
                                  half_height_m * (2.0 * (r + jitter_z) / rows - 1.0));
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int a = r * (cols + 1) + c, b = a + 1, d = a + cols + 1, e = d + 1;
      if ((r + c) % 2 == 0) {
        mesh->triangles.emplace_back(a, b, e);
        mesh->triangles.emplace_back(a, e, d);
      } else {
        mesh->triangles.emplace_back(a, b, d);
        mesh->triangles.emplace_back(b, e, d);
      }
    }
  }
  SceneObject wall;
  wall.instance_id = 1;
  wall.class_id = kWall;
  Part part;
  part.shape = ShapeType::kMesh;
  part.mesh = mesh;
  part.T_map_part = MakeIsometryRpy(Vector3d(2.0, 0.1, 1.2), 0.013, 0.0, 0.021);
  wall.parts.push_back(part);
  return wall;
}

TEST(RendererTest, TessellatedWallLeavesNoCracks) {
  Scene scene;
  scene.objects.push_back(TessellatedWall(12.0, 6.0, 90, 45));
  Renderer renderer(scene, NoiseFree());
  EXPECT_EQ(renderer.numTriangles(), 2u * 90u * 45u);
  RenderedFrame frame;
  for (double yaw : {0.0, 0.35, -0.6}) {
    renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0), yaw, 0.05), &frame);
    int holes = 0;
    for (std::size_t i = 0; i < frame.class_id.size(); ++i) holes += frame.class_id[i] != kWall;
    EXPECT_EQ(holes, 0) << "yaw " << yaw;
  }
}

TEST(RendererTest, FanOfSliversCoversTheDiskWithoutCracks) {
  auto mesh = std::make_shared<TriangleMesh>();
  const int kSlivers = 720;
  mesh->vertices.emplace_back(0.0f, 0.0f, 0.0f);
  for (int k = 0; k < kSlivers; ++k) {
    const double a = 2.0 * M_PI * k / kSlivers;
    mesh->vertices.emplace_back(0.0f, std::cos(a), std::sin(a));
  }
  for (int k = 0; k < kSlivers; ++k) mesh->triangles.emplace_back(0, 1 + k, 1 + (k + 1) % kSlivers);
  Scene scene;
  SceneObject disk;
  disk.instance_id = 1;
  disk.class_id = kTable;
  Part part;
  part.shape = ShapeType::kMesh;
  part.mesh = mesh;
  part.T_map_part = MakeIsometry(Vector3d(2.0, 0.0, 1.0), Eigen::Quaterniond::Identity());
  disk.parts.push_back(part);
  scene.objects.push_back(disk);
  Renderer renderer(scene, NoiseFree());
  RenderedFrame frame;
  renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0)), &frame);
  // Radius 525 / 2 px on screen; everything well inside must be covered, nothing outside.
  int inside = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const double r_px = std::hypot(u - 319.5, v - 239.5);
      const std::size_t i = Index(frame, u, v);
      if (r_px < 261.0) {
        ++inside;
        ASSERT_EQ(frame.instance_id[i], 1) << u << "," << v;
        ASSERT_NEAR(frame.depth_m[i], 2.0, 1e-3) << u << "," << v;
      } else if (r_px > 263.5) {
        ASSERT_EQ(frame.instance_id[i], 0) << u << "," << v;
      }
    }
  }
  EXPECT_GT(inside, 200000);
}

TEST(RendererTest, InwardWoundMeshIsStillVisible) {
  // The same quad wound both ways: rendering is two-sided for meshes.
  for (bool flip : {false, true}) {
    auto mesh = std::make_shared<TriangleMesh>();
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& yz : corners) mesh->vertices.emplace_back(0.0f, yz[0], yz[1]);
    mesh->triangles.emplace_back(0, flip ? 2 : 1, flip ? 1 : 2);
    mesh->triangles.emplace_back(0, flip ? 3 : 2, flip ? 2 : 3);
    Scene scene;
    SceneObject quad;
    quad.instance_id = 2;
    quad.class_id = kWall;
    Part part;
    part.shape = ShapeType::kMesh;
    part.mesh = mesh;
    part.T_map_part = MakeIsometry(Vector3d(3.0, 0.0, 1.0), Eigen::Quaterniond::Identity());
    quad.parts.push_back(part);
    scene.objects.push_back(quad);
    Renderer renderer(scene, NoiseFree());
    RenderedFrame frame;
    renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0)), &frame);
    EXPECT_EQ(frame.instance_id[Index(frame, 320, 240)], 2) << "flip " << flip;
    EXPECT_NEAR(frame.depth_m[Index(frame, 320, 240)], 3.0, 1e-3) << "flip " << flip;
  }
}

}  // namespace
}  // namespace asu::sim
