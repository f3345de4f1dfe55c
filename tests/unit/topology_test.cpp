// Exact counts from the topology census on constructed cases.
#include <gtest/gtest.h>

#include "detail/mesh_topology.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh to_tri(const RawMesh& r) {
  TriMesh m;
  m.vertices = r.vertices;
  for (const auto& t : r.triangles)
    m.triangles.push_back({static_cast<int32_t>(t[0]), static_cast<int32_t>(t[1]), static_cast<int32_t>(t[2])});
  return m;
}

TEST(Topology, CubeEdgesAndGenus) {
  auto t = detail::analyze_topology(to_tri(test::make_box({0, 0, 0}, {1, 1, 1})));
  EXPECT_EQ(t.edges, 18);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_TRUE(t.is_closed_manifold_oriented());
}

TEST(Topology, GenusAddsOverComponents) {
  RawMesh two = test::append(test::make_torus(5, 1, 16, 8), test::make_torus(20, 1, 16, 8));
  two = test::append(two, test::make_box({50, 0, 0}, {51, 1, 1}));
  auto t = detail::analyze_topology(to_tri(two));
  EXPECT_EQ(t.components, 3);
  EXPECT_EQ(t.genus, 2);
}

TEST(Topology, TwoHolesThatShareNoVertexAreTwo) {
  RawMesh m = test::make_torus(5, 1, 16, 8);
  m.triangles.erase(m.triangles.begin() + 40);
  m.triangles.erase(m.triangles.begin() + 2);
  auto t = detail::analyze_topology(to_tri(m));
  EXPECT_EQ(t.holes, 2);
  EXPECT_EQ(t.boundary_edges, 6);
}

TEST(Topology, EdgeUsedThreeTimes) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  auto t = detail::analyze_topology(m);
  EXPECT_EQ(t.nonmanifold_edges, 1);
  EXPECT_EQ(t.boundary_edges, 6);
}

}  // namespace
}  // namespace interlock
