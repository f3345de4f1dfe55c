// Print poses on constructed solids: the largest extreme flat face goes on the bed, the
// build volume can overrule it, and the turn is a proper rotation that keeps the solid.
#include <gtest/gtest.h>

#include "interlock/print_orientation.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

int determinant(const std::array<std::array<int, 3>, 3>& r) {
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

// A slab 10 x 20 x 30 mm standing on its small face.
TriMesh standing_slab() { return test::checked_solid(test::make_box({5, -7, 3}, {15, 13, 33})); }

TEST(PrintOrientation, TheLargestFlatFaceGoesOnTheBed) {
  const TriMesh slab = standing_slab();
  const PrintPose p = orient_for_print(slab, {0, 0, 0});
  EXPECT_EQ(determinant(p.rotation), 1);
  EXPECT_TRUE(p.down == 0 || p.down == 1) << p.down;  // a 20 x 30 face (normal along x)
  EXPECT_NEAR(p.bed_area_mm2, 600, 1e-9);
  const Box3 b = bounding_box(p.mesh.vertices);
  EXPECT_NEAR(b.min.x, 0, 1e-12);
  EXPECT_NEAR(b.min.y, 0, 1e-12);
  EXPECT_NEAR(b.min.z, 0, 1e-12);
  EXPECT_NEAR(b.size().z, 10, 1e-12);
  EXPECT_NEAR(signed_volume(p.mesh), signed_volume(slab), 1e-9);  // turned, not mirrored
  EXPECT_NEAR(signed_volume(p.mesh), 6000, 1e-9);
}

TEST(PrintOrientation, TheBuildVolumeCanOverruleTheLargestFace) {
  // Lying flat needs a 20 x 30 footprint; a 25 x 25 x 40 printer only takes it standing on
  // a 10 x 20 face (10 x 30 would need 30 on the bed).
  const PrintPose p = orient_for_print(standing_slab(), {25, 25, 40});
  EXPECT_TRUE(p.fits);
  EXPECT_NEAR(p.bed_area_mm2, 200, 1e-9);
  const Box3 b = bounding_box(p.mesh.vertices);
  EXPECT_NEAR(b.size().z, 30, 1e-12);
  EXPECT_LE(b.size().x, 25);
  EXPECT_LE(b.size().y, 25);
  EXPECT_FALSE(orient_for_print(standing_slab(), {25, 25, 25}).fits);
}

// The fallback when a pose's float rounding leaves a degenerate face: the other quarter
// turns about z keep the same face on the bed and the bed's corner, and say whether the
// turned footprint fits.
TEST(PrintOrientation, AQuarterTurnAboutZKeepsTheBedFaceAndTheCorner) {
  const TriMesh slab = standing_slab();
  const PrintPose p = orient_for_print(slab, {0, 0, 0});
  const Box3 b0 = bounding_box(p.mesh.vertices);
  for (int q = 1; q < 4; ++q) {
    const PrintPose t = turned_about_z(slab, p, q, {0, 0, 0});
    EXPECT_EQ(determinant(t.rotation), 1);
    EXPECT_EQ(t.down, p.down);
    EXPECT_TRUE(t.fits);
    const Box3 b = bounding_box(t.mesh.vertices);
    EXPECT_NEAR(b.min.x, 0, 1e-12);
    EXPECT_NEAR(b.min.y, 0, 1e-12);
    EXPECT_NEAR(b.min.z, 0, 1e-12);
    EXPECT_NEAR(b.size().z, b0.size().z, 1e-12);  // the same face on the bed
    // Odd turns swap the footprint's sides, even ones keep them.
    EXPECT_NEAR(b.size().x, q % 2 ? b0.size().y : b0.size().x, 1e-12) << q;
    EXPECT_NEAR(signed_volume(t.mesh), signed_volume(slab), 1e-9);
    // Every vertex is the rotation and translation applied to the part's own.
    for (size_t v = 0; v < slab.vertices.size(); ++v) {
      const Vec3& s = slab.vertices[v];
      for (int a = 0; a < 3; ++a) {
        const auto& row = t.rotation[size_t(a)];
        EXPECT_NEAR(t.mesh.vertices[v][a], row[0] * s.x + row[1] * s.y + row[2] * s.z + t.translation[a], 1e-12);
      }
    }
  }
  // A footprint of 20 x 30 (lying on a 20 x 30 face) fits a 31 x 21 bed one way round only.
  const PrintPose lying = orient_for_print(slab, {31, 21, 40});
  ASSERT_TRUE(lying.fits);
  EXPECT_FALSE(turned_about_z(slab, lying, 1, {31, 21, 40}).fits);
  EXPECT_TRUE(turned_about_z(slab, lying, 2, {31, 21, 40}).fits);
}

// An L of two boxes: the long bottom face is the resting face, not the taller one's top.
TEST(PrintOrientation, OnlyFacesOnTheExtremePlaneCount) {
  RawMesh l = test::make_voxel_solid({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}}, 10, {0, 0, 0});
  const PrintPose p = orient_for_print(test::checked_solid(l), {0, 0, 0});
  // Faces at the extremes: -z 30x10 = 300, +z only the tall box's top (100: the lower top
  // at z = 10 is not extreme), -x 10x20 = 200, +x 100, +-y 300 + 100 = 400 each.
  EXPECT_TRUE(p.down == 2 || p.down == 3) << p.down;
  EXPECT_NEAR(p.bed_area_mm2, 400, 1e-9);
}

// No face is flat (a whole organic model, say): the pose whose first layer holds the most
// wins over the lower one. A square pyramid, base 20 x 20 mm slightly dished (its centre
// 0.05 mm up), apex 30 mm high: on its side it is only 20 mm tall, but it touches the bed
// along one edge; on its base it has the whole base within the first layer.
TEST(PrintOrientation, WithoutAFlatFaceTheFirstLayerContactDecides) {
  RawMesh pyramid;
  pyramid.vertices = {{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}, {0, 0, 0.05}, {0, 0, 30}};
  pyramid.triangles = {{0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0},   // base, facing -z
                       {0, 1, 5}, {1, 2, 5}, {2, 3, 5}, {3, 0, 5}};  // sides
  const PrintPose p = orient_for_print(test::checked_solid(pyramid), {0, 0, 0});
  EXPECT_EQ(p.bed_area_mm2, 0);  // nothing is exactly flat
  EXPECT_EQ(p.down, 5) << "the base (-z) down";
}

}  // namespace
}  // namespace interlock
