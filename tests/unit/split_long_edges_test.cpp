// Longest-edge bisection: every edge ends no longer than asked, the surface does not move
// (volume, area, every vertex on it), it stays closed and consistently oriented, the
// angles stay bounded, and only the selected faces are refined.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "detail/split_long_edges.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh box_mesh() { return test::checked_solid(test::make_box({0, 0, 0}, {10, 10, 10})); }

double longest_edge(const TriMesh& m, const std::array<int32_t, 3>& t) {
  double l = 0;
  for (int e = 0; e < 3; ++e) l = std::max(l, norm(m.vertices[size_t(t[size_t(e)])] - m.vertices[size_t(t[size_t((e + 1) % 3)])]));
  return l;
}

double smallest_angle(const TriMesh& m) {
  double worst = M_PI;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3 p = m.vertices[size_t(t[size_t(e)])];
      const Vec3 u = m.vertices[size_t(t[size_t((e + 1) % 3)])] - p, v = m.vertices[size_t(t[size_t((e + 2) % 3)])] - p;
      worst = std::min(worst, std::acos(std::clamp(dot(u, v) / (norm(u) * norm(v)), -1.0, 1.0)));
    }
  return worst;
}

/// Every directed edge once, and its reverse once: closed and consistently oriented.
void expect_closed_and_oriented(const TriMesh& m) {
  std::map<std::pair<int32_t, int32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[size_t(e)], t[size_t((e + 1) % 3)]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "->" << edge.second << " has no twin";
  }
}

bool on_box_surface(Vec3 p) {
  return p.x == 0 || p.x == 10 || p.y == 0 || p.y == 10 || p.z == 0 || p.z == 10;
}

TEST(SplitLongEdges, AllFacesEndShortOnTheSameSurface) {
  TriMesh m = box_mesh();
  const double angle_before = smallest_angle(m);
  std::vector<int32_t> all(m.triangles.size());
  for (size_t f = 0; f < all.size(); ++f) all[f] = int32_t(f);
  const size_t v0 = m.vertices.size(), f0 = m.triangles.size();
  const detail::SplitStats s = detail::split_long_edges(m, all, 3.0);
  EXPECT_EQ(s.skipped, 0);
  EXPECT_TRUE(s.complete);
  EXPECT_GT(s.splits, 0);
  EXPECT_EQ(m.vertices.size(), v0 + size_t(s.splits));
  EXPECT_EQ(m.triangles.size(), f0 + 2 * size_t(s.splits));
  for (const auto& t : m.triangles) EXPECT_LE(longest_edge(m, t), 3.0);
  EXPECT_NEAR(signed_volume(m), 1000.0, 1e-9);
  EXPECT_NEAR(surface_area(m), 600.0, 1e-9);
  for (const Vec3& p : m.vertices) EXPECT_TRUE(on_box_surface(p)) << p.x << " " << p.y << " " << p.z;
  expect_closed_and_oriented(m);
  EXPECT_GE(smallest_angle(m), 0.5 * angle_before - 1e-12);
  // The same mesh again: the same result, vertex for vertex.
  TriMesh again = box_mesh();
  detail::split_long_edges(again, all, 3.0);
  EXPECT_EQ(again.vertices, m.vertices);
  EXPECT_EQ(again.triangles, m.triangles);
}

TEST(SplitLongEdges, OnlyTheSelectedFacesAreRefined) {
  TriMesh m = box_mesh();
  std::vector<int32_t> top;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    bool up = true;
    for (int32_t v : m.triangles[f]) up = up && m.vertices[size_t(v)].z == 10;
    if (up) top.push_back(int32_t(f));
  }
  ASSERT_EQ(top.size(), 2u);
  const TriMesh before = m;
  const detail::SplitStats s = detail::split_long_edges(m, top, 3.0);
  EXPECT_TRUE(s.complete);
  EXPECT_GT(s.splits, 0);
  // Every new vertex lies in the top face (its edges and inside it) ...
  for (size_t v = before.vertices.size(); v < m.vertices.size(); ++v) EXPECT_EQ(m.vertices[v].z, 10);
  // ... whose pieces are all short now; the sides are split only along the top's rim.
  size_t in_top = 0, untouched = 0;
  for (const auto& t : m.triangles) {
    bool up = true;
    for (int32_t v : t) up = up && m.vertices[size_t(v)].z == 10;
    if (up) {
      ++in_top;
      EXPECT_LE(longest_edge(m, t), 3.0);
    }
  }
  for (size_t f = 0; f < before.triangles.size(); ++f) untouched += m.triangles[f] == before.triangles[f];
  EXPECT_GT(in_top, 2u * 16);  // 100 mm^2 in pieces of at most 4.5 mm^2 (legs <= 3)
  // The bottom's two faces and the side faces that touch the top's rim at one vertex only
  // are as they were: a side triangle has its long edge on the rim or not at all.
  size_t bottom = 0;
  for (size_t f = 0; f < before.triangles.size(); ++f) {
    bool down = true;
    for (int32_t v : before.triangles[f]) down = down && before.vertices[size_t(v)].z == 0;
    if (down) {
      ++bottom;
      EXPECT_EQ(m.triangles[f], before.triangles[f]);
    }
  }
  EXPECT_EQ(bottom, 2u);
  EXPECT_GE(untouched, 2u);
  EXPECT_NEAR(signed_volume(m), 1000.0, 1e-9);
  expect_closed_and_oriented(m);
}

TEST(SplitLongEdges, NothingLongNothingSplit) {
  TriMesh m = box_mesh();
  const TriMesh before = m;
  std::vector<int32_t> all(m.triangles.size());
  for (size_t f = 0; f < all.size(); ++f) all[f] = int32_t(f);
  const detail::SplitStats s = detail::split_long_edges(m, all, 20.0);  // the diagonals are 14.1
  EXPECT_EQ(s.splits, 0);
  EXPECT_EQ(m.vertices, before.vertices);
  EXPECT_EQ(m.triangles, before.triangles);
}

}  // namespace
}  // namespace interlock
