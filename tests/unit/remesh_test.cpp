// CGAL's isotropic remeshing on the faces around a selection gives the mesh the remeshing of
// the whole mesh gives, element for element (the same vertex positions and triangles in the
// same order), on constructed spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "cgal/surface_ops.h"
#include "interlock/mesh.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh sphere(double r, int nu, int nv) { return test::checked_solid(test::make_sphere(r, nu, nv)); }

/// Faces whose centroid satisfies `keep`.
template <class Keep>
std::vector<int32_t> faces_where(const TriMesh& m, Keep keep) {
  std::vector<int32_t> out;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    Vec3 c{0, 0, 0};
    for (int32_t v : m.triangles[f]) c = c + m.vertices[size_t(v)];
    if (keep(c * (1.0 / 3))) out.push_back(int32_t(f));
  }
  return out;
}

void expect_same_as_whole(const TriMesh& m, const std::vector<int32_t>& faces, double edge, int iterations) {
  auto patch = cgal::remesh_isotropic(m, faces, edge, iterations);
  auto whole = cgal::remesh_isotropic_whole(m, faces, edge, iterations);
  ASSERT_TRUE(patch) << patch.error().message;
  ASSERT_TRUE(whole) << whole.error().message;
  const TriMesh& a = patch.value();
  const TriMesh& b = whole.value();
  // The remeshing did change the mesh: the comparison is not of two copies of the input.
  EXPECT_NE(a.triangles.size(), m.triangles.size());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  size_t moved = 0, other = 0;
  for (size_t i = 0; i < a.vertices.size(); ++i)
    moved += !(a.vertices[i].x == b.vertices[i].x && a.vertices[i].y == b.vertices[i].y && a.vertices[i].z == b.vertices[i].z);
  for (size_t i = 0; i < a.triangles.size(); ++i) other += a.triangles[i] != b.triangles[i];
  EXPECT_EQ(moved, 0u);
  EXPECT_EQ(other, 0u);
}

TEST(RemeshIsotropic, ACapRemeshedFinerIsTheWholeMeshsRemeshing) {
  const TriMesh m = sphere(2, 48, 24);
  const auto cap = faces_where(m, [](const Vec3& c) { return c.z > 1.75; });
  ASSERT_GT(cap.size(), 20u);
  ASSERT_LT(cap.size(), m.triangles.size() / 4);
  expect_same_as_whole(m, cap, 0.08, 2);
}

TEST(RemeshIsotropic, TwoPatchesCoarsenedAreTheWholeMeshsRemeshing) {
  // Two caps apart (two patches, two projection trees), coarser than the input: collapses
  // free slots that later splits take again.
  const TriMesh m = sphere(2, 96, 48);
  const auto caps = faces_where(m, [](const Vec3& c) { return c.z > 1.8 || c.x > 1.6; });
  ASSERT_LT(caps.size(), m.triangles.size() / 2);
  expect_same_as_whole(m, caps, 0.3, 2);
}

TEST(RemeshIsotropic, ABandMixedFinerAndCoarserIsTheWholeMeshsRemeshing) {
  const TriMesh m = sphere(2, 64, 32);
  const auto band = faces_where(m, [](const Vec3& c) { return std::abs(c.z) < 0.5; });
  expect_same_as_whole(m, band, 0.15, 3);
}

}  // namespace
}  // namespace interlock
