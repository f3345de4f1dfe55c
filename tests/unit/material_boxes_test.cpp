// Where the material lies in each voxel: exact boxes on constructed solids (clipped
// surface, solid corners, slivers in empty voxels), and the build-volume tests that use
// them in attachment and verification.
#include <gtest/gtest.h>

#include "interlock/attach_boundary.h"
#include "interlock/material_boxes.h"
#include "interlock/sample_voxels.h"
#include "interlock/verify_interlocking.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::unit_grid;

void expect_box(const MaterialBox& b, Vec3 lo, Vec3 hi) {
  ASSERT_FALSE(b.empty());
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b.lo[a], lo[a], 1e-12) << "axis " << a;
    EXPECT_NEAR(b.hi[a], hi[a], 1e-12) << "axis " << a;
  }
}

TEST(MaterialBoxes, ABoxAcrossTwoVoxelsIsClippedAtTheirFace) {
  const TriMesh m = test::checked_solid(test::make_box({0.3, 0.2, 0.1}, {1.7, 0.9, 0.6}));
  const VoxelGrid g = sample_voxels(m, unit_grid(2, 1, 1), {});
  const auto boxes = material_reach_boxes(m, g);
  expect_box(boxes[0], {0.3, 0.2, 0.1}, {1.0, 0.9, 0.6});
  expect_box(boxes[1], {1.0, 0.2, 0.1}, {1.7, 0.9, 0.6});
}

// No surface inside a full voxel: its corners give the whole cell.
TEST(MaterialBoxes, FullVoxelsSpanTheirCell) {
  const TriMesh m = test::checked_solid(test::make_box({-0.5, -0.5, -0.5}, {2.5, 1.5, 1.5}));
  GridSpec s = unit_grid(2, 1, 1);
  const VoxelGrid g = sample_voxels(m, s, {});
  ASSERT_EQ(g.cells[0].type, VoxelType::Full);
  EXPECT_EQ(g.cells[0].corners, 0xFF);
  const auto boxes = material_reach_boxes(m, g);
  expect_box(boxes[0], {0, 0, 0}, {1, 1, 1});
  expect_box(boxes[1], {1, 0, 0}, {2, 1, 1});
}

// A tilted tetrahedron corner in a voxel: the box is that of the clipped triangles, not
// of the sample points (which stop up to a sample spacing short of the surface).
TEST(MaterialBoxes, TheBoxReachesTheSurfaceBetweenSamples) {
  // A box whose faces lie between sample planes (spacing 1/8).
  const TriMesh m = test::checked_solid(test::make_box({0.07, 0.07, 0.07}, {0.93, 0.55, 0.81}));
  const VoxelGrid g = sample_voxels(m, unit_grid(1, 1, 1), {});
  ASSERT_EQ(g.cells[0].type, VoxelType::Partial);
  EXPECT_EQ(g.cells[0].corners, 0);
  expect_box(material_reach_boxes(m, g)[0], {0.07, 0.07, 0.07}, {0.93, 0.55, 0.81});
}

// A sliver between sample points in an empty voxel: the part owning the neighbour may
// hold it after CSG (its solid reaches h/2 into the empty voxel), so its reach includes it.
TEST(MaterialBoxes, ASliverInAnEmptyNeighbourCountsForTheNeighbour) {
  RawMesh raw = test::append(test::make_box({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}),
                             test::make_box({1.01, 0.01, 0.01}, {1.1, 0.1, 0.1}));
  const TriMesh m = test::checked_solid(raw);
  const VoxelGrid g = sample_voxels(m, unit_grid(3, 1, 1), {});
  ASSERT_EQ(g.cells[1].type, VoxelType::Empty);
  const auto boxes = material_reach_boxes(m, g);
  expect_box(boxes[0], {0.2, 0.01, 0.01}, {1.1, 0.8, 0.8});
  EXPECT_TRUE(boxes[1].empty());
}

TEST(MaterialBoxes, FitsAnyAxisOrderWithSlack) {
  MaterialBox b{{0, 0, 0}, {3, 1, 2}};
  EXPECT_TRUE(fits_build_volume(b, {1.5, 2.5, 3.5}));
  EXPECT_FALSE(fits_build_volume(b, {3, 3, 0.9}));
  EXPECT_FALSE(fits_build_volume(b, {3, 3, 3}, 1e-3));  // no room for the STL's rounding
  EXPECT_TRUE(fits_build_volume(b, {3, 3, 3}, 0));
  EXPECT_TRUE(fits_build_volume(MaterialBox{}, {1, 1, 1}));
}

// A part 3 voxels long whose end voxels are a third full fits 1.8 voxels of printer:
// attachment and the verifier both measure the material, not the voxels.
TEST(MaterialBoxes, AttachAndVerifyMeasureTheMaterial) {
  const TriMesh m = test::checked_solid(test::make_box({0.6, 0, 0}, {2.4, 1, 1}));
  const VoxelGrid g = sample_voxels(m, unit_grid(3, 1, 1), {});
  const auto material = material_reach_boxes(m, g);
  PartLayout layout;
  layout.dims = {3, 1, 1};
  layout.part_count = 2;
  layout.labels = {0, 1, 2};
  layout.solid = {0, 1, 1};
  layout.directions = {2, -1};  // part 1 leaves +y (nothing blocks it; no interlocking asked)
  VoxelClasses classes;
  classes.roles = {CellRole::Boundary, CellRole::Internal, CellRole::Internal};
  AttachOptions o;
  o.build_volume = {1, 1, 1};  // in voxels: a part of 2 voxels does not fit
  PartLayout by_voxels = layout;
  EXPECT_FALSE(attach_boundary_voxels(by_voxels, g, classes, o).ok());
  o.build_volume_mm = {1.5, 1.5, 1.5};
  o.material = &material;
  PartLayout by_material = layout;
  EXPECT_TRUE(attach_boundary_voxels(by_material, g, classes, o).ok());
  EXPECT_EQ(by_material.labels[0], 1);  // 0.4 + 1 = 1.4 of material along x
  o.build_volume_mm = {1.3, 1.3, 1.3};
  PartLayout too_small = layout;
  EXPECT_FALSE(attach_boundary_voxels(too_small, g, classes, o).ok());

  VerifyOptions v;
  v.group_size = 1000;  // only the geometric checks matter here
  v.build_volume_mm = {1.5, 1.5, 1.5};
  v.material = &material;
  const auto with = [&](double limit) {
    v.build_volume_mm = {limit, limit, limit};
    for (const VerifyFailure& f : verify_interlocking(by_material, v).failures)
      if (f.check == "build_volume") return false;
    return true;
  };
  EXPECT_TRUE(with(1.5));
  EXPECT_FALSE(with(1.3));
}

// The expected reach: each boundary voxel goes to the nearest internal voxel over faces
// that carry material.
TEST(MaterialBoxes, ExpectedReachGathersTheNearestBoundaryVoxels) {
  const TriMesh m = test::checked_solid(test::make_box({0.5, 0, 0}, {3.5, 1, 1}));
  const VoxelGrid g = sample_voxels(m, unit_grid(4, 1, 1), {});
  const auto material = material_reach_boxes(m, g);
  const std::vector<uint8_t> domain = {0, 1, 1, 0};
  const auto reach = expected_reach_in_voxels(g, material, domain);
  expect_box(reach[1], {0.5, 0, 0}, {2, 1, 1});
  expect_box(reach[2], {2, 0, 0}, {3.5, 1, 1});
  EXPECT_TRUE(reach[0].empty());
  // The owners behind it: each domain cell owns itself, each end voxel its neighbour.
  EXPECT_EQ(reach_owners(g, domain), (std::vector<CellIndex>{1, 1, 2, 2}));
}

}  // namespace
}  // namespace interlock
