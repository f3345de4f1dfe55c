// Validation on constructed meshes: one test per check, with exact counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "cgal/surface_ops.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::append;
using test::flipped;
using test::make_box;
using test::make_torus;

MeshCheck check(RawMesh m, bool weld = false, LoadOptions o = {}) {
  return check_mesh(std::move(m), weld, "t.obj", o);
}

RawMesh unit_cube() { return make_box({0, 0, 0}, {1, 1, 1}); }

TEST(LoadMesh, CubeIsValid) {
  MeshCheck c = check(unit_cube());
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.vertices, 8);
  EXPECT_EQ(c.report.triangles, 12);
  EXPECT_EQ(c.report.components, 1);
  EXPECT_EQ(c.report.genus, 0);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 1.0);
  EXPECT_EQ(c.report.defects.self_intersecting_pairs, 0);
  EXPECT_TRUE(c.report.warnings.empty());
  EXPECT_EQ(c.report.verdict, "ok");
}

TEST(LoadMesh, TorusHasGenusOneAndItsVolume) {
  const double R = 10, r = 3;
  MeshCheck c = check(make_torus(R, r, 64, 32));
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.genus, 1);
  EXPECT_EQ(c.report.vertices, 64 * 32);
  EXPECT_EQ(c.report.flipped_components, 0) << "fixture must be outward";
  const double analytic = 2 * std::numbers::pi * std::numbers::pi * R * r * r;
  EXPECT_NEAR(c.report.volume_mm3, analytic, 0.01 * analytic);
}

TEST(LoadMesh, UnitsAndScaleConvertToMillimetres) {
  LoadOptions o;
  o.unit = LengthUnit::Centimetre;
  o.scale = 2;
  MeshCheck c = check(unit_cube(), false, o);
  ASSERT_TRUE(c.mesh);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 8000.0);  // (1 cm * 2)^3 = 20^3 mm^3
  EXPECT_DOUBLE_EQ(c.report.bbox_mm.max.x, 20.0);
  o.unit = LengthUnit::Inch;
  o.scale = 1;
  c = check(unit_cube(), false, o);
  EXPECT_NEAR(c.report.volume_mm3, 25.4 * 25.4 * 25.4, 1e-9);
}

TEST(LoadMesh, TwoCubesSharingAnEdgeAreNonManifold) {
  // Cubes [0,1]^3 and [1,2]x[1,2]x[0,1] share the edge x=1,y=1.
  RawMesh m = append(unit_cube(), make_box({1, 1, 0}, {2, 2, 1}));
  MeshCheck c = check(std::move(m), /*weld=*/true);
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.nonmanifold_edges, 1);
  EXPECT_EQ(c.report.defects.nonmanifold_vertices, 2);
  EXPECT_EQ(c.report.defects.boundary_edges, 0);
  EXPECT_EQ(c.report.vertices, 14);
  EXPECT_EQ(c.error->code, ErrorCode::InvalidInput);
  EXPECT_EQ(c.error->message, "t.obj: non-manifold edges: 1; non-manifold vertices: 2");
}

TEST(LoadMesh, TetrahedraSharingOneVertexAreNonManifoldAtThatVertexOnly) {
  RawMesh a;
  a.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  a.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  RawMesh b = a;
  for (Vec3& p : b.vertices) p = Vec3{0, 0, 0} - p;  // point reflection: orientation flips
  b = flipped(b);
  MeshCheck c = check(append(a, b), true);
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.nonmanifold_edges, 0);
  EXPECT_EQ(c.report.defects.nonmanifold_vertices, 1);
}

TEST(LoadMesh, CubeWithOneFaceRemovedHasOneHole) {
  RawMesh m = unit_cube();
  m.triangles.erase(m.triangles.begin(), m.triangles.begin() + 2);  // the z=0 quad
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.holes, 1);
  EXPECT_EQ(c.report.defects.boundary_edges, 4);
  EXPECT_EQ(c.error->message, "t.obj: open boundary: 1 hole, 4 boundary edges");
}

TEST(LoadMesh, CubeWithOneTriangleRemovedHasThreeBoundaryEdges) {
  RawMesh m = unit_cube();
  m.triangles.pop_back();
  MeshCheck c = check(std::move(m));
  EXPECT_EQ(c.report.defects.holes, 1);
  EXPECT_EQ(c.report.defects.boundary_edges, 3);
}

TEST(LoadMesh, OneFlippedFaceIsInconsistentOrientation) {
  RawMesh m = unit_cube();
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.inconsistent_edges, 3);
  EXPECT_NE(c.error->message.find("inconsistent orientation: 3 edges"), std::string::npos);
}

TEST(LoadMesh, AllFacesFlippedIsFixedWithAWarning) {
  MeshCheck c = check(flipped(unit_cube()));
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.flipped_components, 1);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 1.0);
  ASSERT_EQ(c.report.warnings.size(), 1u);
  EXPECT_NE(c.report.warnings[0].find("flipped"), std::string::npos);
}

TEST(LoadMesh, CavityKeepsItsInwardOrientation) {
  // A hollow box: outer shell outward, inner shell inward. Nothing may be flipped.
  RawMesh m = append(make_box({0, 0, 0}, {4, 4, 4}), flipped(make_box({1, 1, 1}, {3, 3, 3})));
  MeshCheck c = check(m);
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.components, 2);
  EXPECT_EQ(c.report.flipped_components, 0);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 64.0 - 8.0);
  // One solid: the cavity's shell encloses none.
  ASSERT_EQ(c.report.solids.size(), 1u);
  EXPECT_DOUBLE_EQ(c.report.solids[0].volume_mm3, 64.0);
  // The same with the cavity wrongly outward: only the cavity is turned.
  c = check(append(make_box({0, 0, 0}, {4, 4, 4}), make_box({1, 1, 1}, {3, 3, 3})));
  ASSERT_TRUE(c.mesh);
  EXPECT_EQ(c.report.flipped_components, 1);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 56.0);
}

TEST(LoadMesh, SeparateComponentsAreAllowedAndCounted) {
  MeshCheck c = check(append(unit_cube(), make_box({3, 0, 0}, {4, 1, 1})));
  ASSERT_TRUE(c.mesh);
  EXPECT_EQ(c.report.components, 2);
  EXPECT_EQ(c.report.genus, 0);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 2.0);
  EXPECT_EQ(c.report.solids.size(), 2u);
}

// The separate solids, largest first with their boxes: a box beside a larger one, and a
// box inside a hollow box's cavity (a ship in a bottle: two solids, one cavity).
TEST(LoadMesh, SeparateSolidsAreListedLargestFirst) {
  MeshCheck c = check(append(make_box({5, 0, 0}, {6, 1, 2}), make_box({0, 0, 0}, {3, 1, 1})));
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  ASSERT_EQ(c.report.solids.size(), 2u);
  EXPECT_DOUBLE_EQ(c.report.solids[0].volume_mm3, 3.0);
  EXPECT_DOUBLE_EQ(c.report.solids[0].bbox_mm.max.x, 3.0);
  EXPECT_DOUBLE_EQ(c.report.solids[1].volume_mm3, 2.0);
  EXPECT_DOUBLE_EQ(c.report.solids[1].bbox_mm.min.x, 5.0);
  EXPECT_DOUBLE_EQ(c.report.solids[1].bbox_mm.max.z, 2.0);
  c = check(append(append(make_box({0, 0, 0}, {6, 6, 6}), flipped(make_box({1, 1, 1}, {5, 5, 5}))),
                   make_box({2, 2, 2}, {3, 3, 3})));
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.components, 3);
  ASSERT_EQ(c.report.solids.size(), 2u);
  EXPECT_DOUBLE_EQ(c.report.solids[0].volume_mm3, 216.0);
  EXPECT_DOUBLE_EQ(c.report.solids[1].volume_mm3, 1.0);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 216.0 - 64.0 + 1.0);
  EXPECT_EQ(separate_solids(c.report), 2u);  // the pipeline refuses it (exit 2)
  // A speck below kSeparateSolidFraction of the volume is left to the run (the crumb
  // check drops it): one solid that counts.
  c = check(append(make_box({0, 0, 0}, {10, 10, 10}), make_box({12, 0, 0}, {12.5, 0.5, 0.5})));
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.solids.size(), 2u);
  EXPECT_EQ(separate_solids(c.report), 1u);
}

TEST(LoadMesh, NonFiniteCoordinatesAreNamed) {
  RawMesh m = unit_cube();
  m.vertices[3].y = std::nan("");
  m.vertices[5].z = INFINITY;
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.nonfinite_vertices, 2);
  EXPECT_EQ(c.error->message, "t.obj: non-finite coordinates: 2 vertices");
}

TEST(LoadMesh, OutOfRangeAndNegativeIndicesAreCounted) {
  RawMesh m = unit_cube();
  m.triangles[0][0] = 8;
  m.triangles[1][2] = -1;
  m.triangles[2][1] = 1000000;
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.bad_indices, 3);
  EXPECT_EQ(c.error->message, "t.obj: out-of-range or negative face indices: 3");
}

TEST(LoadMesh, DegenerateFacesAreCounted) {
  RawMesh m = unit_cube();
  m.triangles.push_back({0, 0, 1});  // repeated corner
  m.vertices.push_back({0.5, 0, 0});
  m.triangles.push_back({0, 1, 8});  // collinear corners
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.report.defects.degenerate_faces, 2);
}

TEST(LoadMesh, ShortPolygonsAreCounted) {
  RawMesh m = unit_cube();
  m.short_polygons = 2;
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_EQ(c.error->message, "t.obj: faces with fewer than 3 corners: 2");
}

TEST(LoadMesh, PillowWithZeroThicknessIsRejectedForZeroVolume) {
  // A closed, manifold, consistently oriented "pillow" squashed flat: two square sheets
  // glued at their rim, 4 rim vertices and 1 centre vertex per sheet.
  RawMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4},   // top sheet (centre 4)
                 {1, 0, 5}, {2, 1, 5}, {3, 2, 5}, {0, 3, 5}};  // bottom sheet (centre 5)
  MeshCheck c = check(std::move(m));
  ASSERT_FALSE(c.mesh);
  EXPECT_TRUE(c.report.defects.zero_volume) << c.report.verdict;
  EXPECT_NE(c.error->message.find("zero volume"), std::string::npos);
}

TEST(LoadMesh, InterpenetratingCubesAreSelfIntersecting) {
  RawMesh m = append(unit_cube(), make_box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}));
  MeshCheck c = check(m);
  ASSERT_FALSE(c.mesh);
  EXPECT_GT(c.report.defects.self_intersecting_pairs, 0);
  EXPECT_NE(c.error->message.find("self-intersections: "), std::string::npos);
  LoadOptions no_repair;
  no_repair.repair = false;
  c = check(m, false, no_repair);
  EXPECT_NE(c.error->message.find("(repair disabled by --no-repair)"), std::string::npos);
}

TEST(LoadMesh, WeldingMergesOnlyIdenticalPositions) {
  // A cube as 12 separate triangles (36 vertices), as STL stores it.
  RawMesh cube = unit_cube(), soup;
  for (const auto& t : cube.triangles) {
    const auto base = static_cast<int64_t>(soup.vertices.size());
    for (int64_t v : t) soup.vertices.push_back(cube.vertices[static_cast<size_t>(v)]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  MeshCheck open = check(soup, false);
  EXPECT_EQ(open.report.defects.boundary_edges, 36);
  MeshCheck welded = check(soup, true);
  ASSERT_TRUE(welded.mesh) << welded.report.verdict;
  EXPECT_EQ(welded.report.welded_vertices, 28);
  EXPECT_EQ(welded.report.vertices, 8);
}

TEST(LoadMesh, UnreferencedVerticesAreDropped) {
  RawMesh m = unit_cube();
  m.vertices.push_back({5, 5, 5});
  MeshCheck c = check(std::move(m));
  ASSERT_TRUE(c.mesh);
  EXPECT_EQ(c.report.unreferenced_vertices, 1);
  EXPECT_EQ(c.mesh->vertices.size(), 8u);
}

}  // namespace
}  // namespace interlock

namespace interlock {
namespace {

TEST(SelfIntersections, TheTwoHalvesFindThePairsOfTheWholeMesh) {
  // Two balls through each other along x: the split at the median face centre runs
  // through the circle where they cross, so pairs lie below, above and across it.
  const RawMesh raw = test::append(test::make_icosphere(1.0, 3), test::translated(test::make_icosphere(1.0, 3), {1.2, 0.1, 0.05}));
  TriMesh mesh;
  mesh.vertices = raw.vertices;
  for (const auto& t : raw.triangles) mesh.triangles.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  auto whole = cgal::find_self_intersections(mesh, SIZE_MAX);
  auto halves = cgal::find_self_intersections(mesh, 0);
  ASSERT_TRUE(whole);
  ASSERT_TRUE(halves);
  EXPECT_GT(whole.value().pairs, 40);
  EXPECT_EQ(halves.value().pairs, whole.value().pairs);
  EXPECT_EQ(halves.value().faces, whole.value().faces);
}

}  // namespace
}  // namespace interlock
