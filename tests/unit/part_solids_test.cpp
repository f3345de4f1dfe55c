// Part solids and CSG on constructed layouts: the clearance is exactly where the issue puts
// it (half per mating face, none on the outer surface), meshes are closed 2-manifolds even
// where voxels touch diagonally, and cutting the model keeps its volume.
#include <gtest/gtest.h>

#include <cmath>

#include "cgal/surface_ops.h"
#include "detail/box_union_mesh.h"
#include "detail/mesh_topology.h"
#include "interlock/cut_parts.h"
#include "interlock/part_solids.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

PartLayout layout_of(std::array<int, 3> dims, std::vector<PartId> labels, int parts) {
  PartLayout l;
  l.dims = dims;
  l.labels = std::move(labels);
  l.solid.assign(l.labels.size(), 1);
  l.part_count = parts;
  l.directions.assign(size_t(parts), -1);
  return l;
}

GridSpec unit_grid(std::array<int, 3> dims) {
  GridSpec g;
  g.origin = {0, 0, 0};
  g.voxel_size = 1;
  g.dims = dims;
  return g;
}

int8_t side(const TriMesh& m, Vec3 p) { return cgal::side_of_mesh(m, {p})[0]; }

void expect_closed_manifold(const TriMesh& m) {
  const detail::Topology t = detail::analyze_topology(m);
  EXPECT_TRUE(t.is_closed_manifold_oriented()) << "boundary " << t.boundary_edges << " nm edges "
                                               << t.nonmanifold_edges << " nm vertices " << t.nonmanifold_vertices;
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_FALSE(cgal::does_self_intersect(m));
}

TEST(BoxUnionMesh, SingleCellIsAClosedBoxOfTheRightVolume) {
  detail::RectilinearOccupancy occ;
  occ.planes = {std::vector<double>{0, 2}, std::vector<double>{0, 3}, std::vector<double>{1, 5}};
  occ.occupied = {1};
  const auto m = detail::build_box_union_mesh(occ, 0.01);
  EXPECT_EQ(m.mesh.vertices.size(), 8u);
  EXPECT_EQ(m.mesh.triangles.size(), 12u);
  EXPECT_DOUBLE_EQ(signed_volume(m.mesh), 24.0);
  expect_closed_manifold(m.mesh);
}

TEST(BoxUnionMesh, DiagonalEdgeAndCornerContactsAreSplit) {
  // Two cells meeting along an edge, and two meeting at a corner only.
  for (const std::vector<uint8_t>& occupied :
       {std::vector<uint8_t>{1, 0, 0, 1, 0, 0, 0, 0}, std::vector<uint8_t>{1, 0, 0, 0, 0, 0, 0, 1}}) {
    detail::RectilinearOccupancy occ;
    for (auto& p : occ.planes) p = {0, 1, 2};
    occ.occupied = occupied;
    const auto m = detail::build_box_union_mesh(occ, 0.001);
    expect_closed_manifold(m.mesh);
    EXPECT_EQ(detail::analyze_topology(m.mesh).components, 2);
    EXPECT_NEAR(signed_volume(m.mesh), 2.0, 1e-2);
  }
  // Six cells of a 2x2x2 block, the two empty ones touching at the centre only: the
  // centre point becomes two vertices, the solid stays one closed 2-manifold.
  detail::RectilinearOccupancy occ;
  for (auto& p : occ.planes) p = {0, 1, 2};
  occ.occupied = {0, 1, 1, 1, 1, 1, 1, 0};
  const auto m = detail::build_box_union_mesh(occ, 0.001);
  expect_closed_manifold(m.mesh);
  EXPECT_EQ(m.split_vertices, 1);
  EXPECT_EQ(detail::analyze_topology(m.mesh).components, 1);
}

TEST(BoxUnionMesh, EveryRandomOccupancyGivesAClosedManifoldWithoutSelfIntersections) {
  // 300 random 3x3x3 occupancies on uneven planes: every diagonal contact pattern occurs.
  uint64_t state = 12345;
  auto next = [&] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
  for (int trial = 0; trial < 300; ++trial) {
    detail::RectilinearOccupancy occ;
    for (auto& p : occ.planes) p = {0, 0.7, 1.9, 2.4};
    occ.occupied.resize(27);
    int count = 0;
    for (auto& o : occ.occupied) count += (o = uint8_t(next() % 2));
    const auto m = detail::build_box_union_mesh(occ, 0.01);
    if (count == 0) continue;
    const detail::Topology t = detail::analyze_topology(m.mesh);
    ASSERT_TRUE(t.is_closed_manifold_oriented()) << "trial " << trial;
    ASSERT_FALSE(cgal::does_self_intersect(m.mesh)) << "trial " << trial;
    double expected = 0;
    for (int c = 0; c < 27; ++c)
      if (occ.occupied[size_t(c)])
        expected += (occ.planes[0][size_t(c % 3 + 1)] - occ.planes[0][size_t(c % 3)]) *
                    (occ.planes[1][size_t(c / 3 % 3 + 1)] - occ.planes[1][size_t(c / 3 % 3)]) *
                    (occ.planes[2][size_t(c / 9 + 1)] - occ.planes[2][size_t(c / 9)]);
    ASSERT_NEAR(signed_volume(m.mesh), expected, 0.05 * double(m.split_vertices + m.nonmanifold_edges) + 1e-9)
        << "trial " << trial;
  }
}

TEST(PartSolids, TwoUnitCubesSharingAFaceEndUpExactlyTheClearanceApart) {
  const auto layout = layout_of({2, 1, 1}, {1, 2}, 2);
  SolidOptions options;
  options.clearance_mm = 0.2;
  auto solids = build_part_solids(unit_grid({2, 1, 1}), layout, options);
  ASSERT_TRUE(solids) << solids.error().message;
  const TriMesh& a = solids.value()[0].mesh;
  const TriMesh& b = solids.value()[1].mesh;
  expect_closed_manifold(a);
  expect_closed_manifold(b);
  // The mating face: part 1 ends at 1 - 0.1, part 2 starts at 1 + 0.1.
  EXPECT_EQ(side(a, {0.899, 0.5, 0.5}), 1);
  EXPECT_EQ(side(a, {0.9, 0.5, 0.5}), 0);
  EXPECT_EQ(side(a, {0.901, 0.5, 0.5}), -1);
  EXPECT_EQ(side(b, {1.099, 0.5, 0.5}), -1);
  EXPECT_EQ(side(b, {1.1, 0.5, 0.5}), 0);
  EXPECT_EQ(side(b, {1.101, 0.5, 0.5}), 1);
  // Outer faces are not inset: the solids reach past the model surface.
  for (Vec3 p : {Vec3{-0.2, 0.5, 0.5}, Vec3{0.3, -0.2, 0.5}, Vec3{0.3, 1.2, 0.5}, Vec3{0.3, 0.5, 1.4}})
    EXPECT_EQ(side(a, p), 1) << p.x << " " << p.y << " " << p.z;
  for (Vec3 p : {Vec3{2.2, 0.5, 0.5}, Vec3{1.7, 0.5, -0.3}})
    EXPECT_EQ(side(b, p), 1) << p.x << " " << p.y << " " << p.z;

  // Cut with the model (the two cubes): each part keeps 0.9 of its cube, 0.2 apart.
  const TriMesh model = test::checked_solid(test::make_box({0, 0, 0}, {2, 1, 1}));
  for (CsgMethod method : {CsgMethod::Epick, CsgMethod::Epeck, CsgMethod::Nef}) {
    auto cut = cut_parts(model, solids.value(), method);
    ASSERT_TRUE(cut) << csg_method_name(method) << ": " << cut.error().message;
    const auto& p = cut.value().parts;
    EXPECT_NEAR(p[0].volume_mm3, 0.9, 1e-6);
    EXPECT_NEAR(p[1].volume_mm3, 0.9, 1e-6);
    EXPECT_NEAR(p[0].bbox.min.x, 0.0, 1e-6);
    EXPECT_NEAR(p[0].bbox.max.x, 0.9, 1e-6);
    EXPECT_NEAR(p[1].bbox.min.x, 1.1, 1e-6);
    EXPECT_NEAR(p[1].bbox.min.x - p[0].bbox.max.x, 0.2, 1e-6);
    EXPECT_NEAR(p[0].bbox.max.y, 1.0, 1e-6);  // the outer surface untouched
    EXPECT_NEAR(p[1].bbox.max.z, 1.0, 1e-6);
  }
}

TEST(PartSolids, ZeroClearanceKeepsTheWholeModel) {
  // A 3x3x1 slab in a checkerboard of two parts plus a centre: parts touch along edges
  // (diagonal voxels of one part), which the mesher splits.
  const auto layout = layout_of({3, 3, 1}, {1, 2, 1, 2, 1, 2, 1, 2, 1}, 2);
  SolidOptions options;
  options.clearance_mm = 0;
  auto solids = build_part_solids(unit_grid({3, 3, 1}), layout, options);
  ASSERT_TRUE(solids);
  for (const PartSolid& s : solids.value()) {
    expect_closed_manifold(s.mesh);
    EXPECT_GT(s.nonmanifold_edges, 0);
  }
  const TriMesh model = test::checked_solid(test::make_box({0.05, 0.05, 0.1}, {2.95, 2.95, 0.9}));
  auto cut = cut_parts(model, solids.value(), CsgMethod::Auto);
  // Part 1 is five voxels meeting only along edges: not one component, so it must fail
  // loudly rather than be written.
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error().message.find("part 1"), std::string::npos) << cut.error().message;
  // A clean cut in pieces is the shape, not the arithmetic: the exact kernels are not
  // tried on it (they would spend their time and give the same pieces).
  EXPECT_NE(cut.error().message.find("epick-near: 5 components, a clean cut in pieces"), std::string::npos)
      << cut.error().message;
  EXPECT_EQ(cut.error().message.find("; epick:"), std::string::npos) << cut.error().message;
  EXPECT_EQ(cut.error().message.find("epeck"), std::string::npos) << cut.error().message;
  EXPECT_EQ(cut.error().message.find("nef"), std::string::npos) << cut.error().message;
}

TEST(PartSolids, ClearanceOfHalfAVoxelIsRefused) {
  const auto layout = layout_of({2, 1, 1}, {1, 2}, 2);
  SolidOptions options;
  options.clearance_mm = 0.5;
  EXPECT_FALSE(build_part_solids(unit_grid({2, 1, 1}), layout, options));
}

TEST(PartSolids, EdgeContactBetweenPartsGetsTheClearanceToo) {
  // Part 1 at (0,0), part 2 at (1,1): they touch along an edge only; the clearance keeps a
  // g x g notch off each so the printed parts do not touch.
  const auto layout = layout_of({2, 2, 1}, {1, 0, 0, 2}, 2);
  auto solids = build_part_solids(unit_grid({2, 2, 1}), layout, SolidOptions{});
  ASSERT_TRUE(solids);
  const TriMesh& a = solids.value()[0].mesh;
  expect_closed_manifold(a);
  EXPECT_EQ(side(a, {0.95, 0.95, 0.5}), -1);
  EXPECT_EQ(side(a, {0.85, 0.95, 0.5}), 1);
  EXPECT_EQ(side(a, {0.95, 0.85, 0.5}), 1);
}

}  // namespace
}  // namespace interlock
