#include "asu_sim/mesh_decimation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::sim {
namespace {

// A UV sphere of radius r centred at c: rings x segments quads, two triangles each, every
// triangle with its own three vertices (a soup, as an exporter without shared vertices writes).
TriangleMesh SphereSoup(const Eigen::Vector3f& c, float r, int rings, int segments) {
  auto at = [&](int i, int j) {
    const double phi = M_PI * i / rings, th = 2.0 * M_PI * j / segments;
    return Eigen::Vector3f(c.x() + r * std::sin(phi) * std::cos(th),
                           c.y() + r * std::sin(phi) * std::sin(th), c.z() + r * std::cos(phi));
  };
  TriangleMesh m;
  auto tri = [&m](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    const int n = static_cast<int>(m.vertices.size());
    m.vertices.push_back(a);
    m.vertices.push_back(b);
    m.vertices.push_back(c);
    m.triangles.emplace_back(n, n + 1, n + 2);
  };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      tri(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      tri(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

Eigen::AlignedBox3f Bounds(const TriangleMesh& m) {
  Eigen::AlignedBox3f b;
  for (const Eigen::Vector3f& v : m.vertices) b.extend(v);
  return b;
}

TEST(MeshDecimation, WeldMergesOnlyEqualPositionsAndDropsDegenerateTriangles) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1e-4f, 0, 0}};
  m.triangles = {{0, 1, 2}, {3, 5, 4}, {2, 1, 0},  // the third repeats the first, wound back
                 {0, 0, 1},                        // degenerate
                 {0, 6, 2},                        // thin but not degenerate at a weld
                 {0, 1, 9}};                       // malformed index
  const TriangleMesh w = DecimateMesh(m, 0.0);
  EXPECT_EQ(w.vertices.size(), 5u);
  EXPECT_EQ(w.triangles.size(), 3u);
  // At a 1 cm cell the thin triangle collapses too.
  EXPECT_EQ(DecimateMesh(m, 0.01).triangles.size(), 2u);
}

TEST(MeshDecimation, CapsTrianglesAndKeepsTheBoundsWithinACell) {
  const TriangleMesh soup = SphereSoup({0.3f, -0.2f, 0.5f}, 0.4f, 60, 120);  // 14400 triangles
  ASSERT_EQ(soup.triangles.size(), 14400u);
  const TriangleMesh welded = DecimateMesh(soup, 0.0);
  EXPECT_EQ(welded.vertices.size(), 59u * 120u + 2u);  // the poles are one vertex each
  const double cell = 0.05;
  const TriangleMesh d = DecimateMesh(soup, cell);
  EXPECT_LT(d.triangles.size(), 2500u);
  EXPECT_GT(d.triangles.size(), 300u);
  const Eigen::AlignedBox3f a = Bounds(soup), b = Bounds(d);
  EXPECT_TRUE(a.contains(b));
  EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), cell);
  EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), cell);
  for (const Eigen::Vector3i& t : d.triangles) {
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(t[k], 0);
      ASSERT_LT(t[k], static_cast<int>(d.vertices.size()));
    }
  }
  // Every vertex is used.
  std::vector<bool> used(d.vertices.size(), false);
  for (const Eigen::Vector3i& t : d.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  // Coarser cells, fewer triangles.
  EXPECT_LT(DecimateMesh(soup, 0.1).triangles.size(), d.triangles.size());
}

TEST(MeshDecimation, IsDeterministic) {
  const TriangleMesh soup = SphereSoup({0, 0, 0}, 0.5f, 20, 40);
  const TriangleMesh a = DecimateMesh(soup, 0.03), b = DecimateMesh(soup, 0.03);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
  for (std::size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]);
}

TEST(MeshDecimation, ShapesSmallerThanACellVanish) {
  const TriangleMesh tiny = SphereSoup({0.01f, 0.01f, 0.01f}, 0.004f, 8, 16);
  EXPECT_TRUE(DecimateMesh(tiny, 0.05).triangles.empty());
  EXPECT_TRUE(DecimateMesh(TriangleMesh(), 0.05).triangles.empty());
}

}  // namespace
}  // namespace asu::sim
