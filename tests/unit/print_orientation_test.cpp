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
