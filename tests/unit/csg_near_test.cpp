// The CSG from the model's faces near the part (CorefineModel::intersect_near) against
// CGAL's Boolean on the whole model: the same solid where both succeed, never a wrong
// solid where the local point tests are ambiguous, and the cut stage's fallback after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "cgal/csg.h"
#include "cgal/surface_ops.h"
#include "detail/box_union_mesh.h"
#include "detail/mesh_topology.h"
#include "interlock/cut_parts.h"
#include "interlock/part_solids.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

/// An L of three boxes on a rectilinear grid (planes off every round number).
TriMesh l_solid(double dx, double dy, double dz) {
  detail::RectilinearOccupancy occ;
  occ.planes = {std::vector<double>{-0.71 + dx, 0.13 + dx, 0.97 + dx}, std::vector<double>{-0.63 + dy, 0.21 + dy, 1.33 + dy},
                std::vector<double>{-0.52 + dz, 0.37 + dz}};
  occ.occupied = {1, 1, 1, 0};
  return detail::build_box_union_mesh(occ, 0.01).mesh;
}

double area(const TriMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec3 p = m.vertices[size_t(t[0])], q = m.vertices[size_t(t[1])], r = m.vertices[size_t(t[2])];
    a += 0.5 * norm(cross(q - p, r - p));
  }
  return a;
}

void expect_clean(const TriMesh& m) {
  const detail::Topology t = detail::analyze_topology(m);
  EXPECT_TRUE(t.is_closed_manifold_oriented());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.degenerate_faces, 0);
  EXPECT_FALSE(cgal::does_self_intersect(m));
}

TEST(CorefineNear, TheSameSolidAsTheWholeModelBoolean) {
  const TriMesh model = test::checked_solid(test::make_icosphere(1.0, 4));  // 5,120 faces
  const cgal::CorefineModel prepared(model);
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{0.31, -0.17, 0.44}, Vec3{-0.4, 0.25, -0.6}, Vec3{0.05, 0.07, 0.9}}) {
    const TriMesh solid = l_solid(offset.x, offset.y, offset.z);
    auto near = prepared.intersect_near(solid);
    auto whole = prepared.intersect(solid, false);
    ASSERT_TRUE(whole) << whole.error().message;
    ASSERT_TRUE(near) << near.error().message;
    expect_clean(near.value());
    // The same faces: a patch wrongly kept or dropped changes the volume and the area by a
    // whole patch, a face lost at a seam opens the surface (expect_clean).
    EXPECT_NEAR(signed_volume(near.value()), signed_volume(whole.value()), 1e-12);
    EXPECT_NEAR(area(near.value()), area(whole.value()), 1e-11);
    EXPECT_EQ(near.value().triangles.size(), whole.value().triangles.size());
  }
}

TEST(CorefineNear, ASolidInsideTheModelComesBackWhole) {
  const TriMesh model = test::checked_solid(test::make_icosphere(3.0, 3));
  const cgal::CorefineModel prepared(model);
  const TriMesh solid = l_solid(0, 0, 0);  // well inside: no intersection curve at all
  auto near = prepared.intersect_near(solid);
  ASSERT_TRUE(near) << near.error().message;
  EXPECT_NEAR(signed_volume(near.value()), signed_volume(solid), 1e-12);
  EXPECT_EQ(near.value().triangles.size(), solid.triangles.size());
}

TEST(CorefineNear, AModelComponentInsideTheSolidIsKept) {
  // Two balls: a small one wholly inside the solid, a large one cut by it.
  const TriMesh model = test::checked_solid(
      test::append(test::translated(test::make_icosphere(0.2, 2), {-0.3, -0.2, -0.05}),
                   test::translated(test::make_icosphere(1.0, 3), {1.6, 0.2, 0})));
  const cgal::CorefineModel prepared(model);
  const TriMesh solid = l_solid(0, 0, 0);
  auto near = prepared.intersect_near(solid);
  auto whole = prepared.intersect(solid, false);
  ASSERT_TRUE(near) << near.error().message;
  ASSERT_TRUE(whole) << whole.error().message;
  EXPECT_EQ(detail::analyze_topology(near.value()).components, 2);
  EXPECT_NEAR(signed_volume(near.value()), signed_volume(whole.value()), 1e-12);
}

TEST(CorefineNear, CoplanarFacesAreLeftToTheWholeModelBoolean) {
  // The solid's faces lie on the model's at y = 0 and z = 0: the local point tests land
  // on the other surface, so intersect_near refuses (keeping the patches met there would
  // give 4/3, not 1), and the cut stage falls back.
  const TriMesh model = test::checked_solid(test::make_box({0, 0, 0}, {2, 2, 2}));
  const TriMesh solid = test::checked_solid(test::make_box({1, 0, 0}, {3, 1, 1}));
  const cgal::CorefineModel prepared(model);
  auto near = prepared.intersect_near(solid);
  ASSERT_FALSE(near) << "volume " << signed_volume(near.value());
  EXPECT_NE(near.error().message.find("coplanar"), std::string::npos) << near.error().message;
  PartSolid part;
  part.mesh = solid;
  auto cut = cut_parts(model, {part}, CsgMethod::Auto);
  ASSERT_TRUE(cut) << cut.error().message;
  EXPECT_NEAR(cut.value().parts[0].volume_mm3, 1.0, 1e-9);
  EXPECT_EQ(cut.value().fallbacks, 0);  // the whole model's Epick is not a slower method
}

TEST(CorefineNear, TheCutStageUsesItAndKeepsTheVolume) {
  const TriMesh model = test::checked_solid(test::make_icosphere(1.0, 4));
  PartSolid a, b;
  a.mesh = l_solid(0, 0, 0);
  b.mesh = l_solid(0.3, -0.2, 0.5);
  auto cut = cut_parts(model, {a, b}, CsgMethod::Auto);
  ASSERT_TRUE(cut) << cut.error().message;
  const cgal::CorefineModel prepared(model);
  for (size_t k = 0; k < 2; ++k) {
    const CutPart& p = cut.value().parts[k];
    EXPECT_EQ(p.method, "epick-near");
    expect_clean(p.mesh);
    auto whole = prepared.intersect(k == 0 ? a.mesh : b.mesh, false);
    ASSERT_TRUE(whole) << whole.error().message;
    EXPECT_NEAR(p.volume_mm3, signed_volume(whole.value()), 1e-5);  // after float32 rounding
  }
}

}  // namespace
}  // namespace interlock
