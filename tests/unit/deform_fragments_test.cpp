// Eq. (1) removes tiny and disconnected fragments from constructed solids, and the result
// is still a valid solid.
#include <gtest/gtest.h>

#include "cgal/surface_ops.h"
#include "interlock/deform_fragments.h"
#include "interlock/load_mesh.h"
#include "interlock/sample_voxels.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh solid(RawMesh raw) { return test::checked_solid(std::move(raw)); }

using test::unit_grid;

void expect_valid_solid(const TriMesh& m) {
  RawMesh raw;
  raw.vertices = m.vertices;
  for (const auto& t : m.triangles) raw.triangles.push_back({t[0], t[1], t[2]});
  MeshCheck c = check_mesh(raw, false, "deformed", {.repair = false});
  EXPECT_TRUE(c.mesh) << c.report.verdict;
}

TEST(DeformFragments, PushesATinyCapOutOfItsVoxel) {
  // A ball of radius 2 whose top pokes 0.015 into the voxel layer z in [3, 4]: the voxel
  // above its pole holds a tiny cap.
  const double r = 2;
  TriMesh ball = solid(test::translated(test::make_sphere(r, 128, 64), {2.5, 2.5, 3.015 - r}));
  const GridSpec spec = unit_grid(5, 5, 4);
  VoxelGrid grid = sample_voxels(ball, spec, {});
  const CellIndex cap = spec.cell_index(2, 2, 3);
  ASSERT_TRUE(grid.cells[size_t(cap)].tiny);
  const double volume_before = signed_volume(ball);
  auto out = deform_fragments(ball, grid, {}, {});
  ASSERT_TRUE(out) << out.error().message;
  const DeformedModel& d = out.value();
  EXPECT_EQ(d.report.tiny_before, grid.count_tiny());
  EXPECT_EQ(d.report.tiny_after, 0);
  EXPECT_EQ(d.grid.count_tiny(), 0);
  EXPECT_EQ(d.grid.count_disconnected(), 0);
  EXPECT_EQ(d.grid.cells[size_t(cap)].type, VoxelType::Empty);
  EXPECT_GE(d.report.fragments_moved, 1);
  EXPECT_GT(d.report.max_displacement_mm, 0.01);  // the pole had to sink past the 0.015 cap
  EXPECT_LT(d.report.max_displacement_voxels, 0.2);
  // Measured on the moved vertices and those off the first remeshing's projections only:
  // the same as the farthest of all.
  EXPECT_EQ(d.report.max_displacement_mm, cgal::max_distance_to_surface(ball, d.mesh.vertices));
  // Every tiny voxel around the ball costs a little volume (and remeshing to h/4 chords).
  EXPECT_NEAR(signed_volume(d.mesh), volume_before, 0.03 * volume_before);
  expect_valid_solid(d.mesh);
  // Deformation disabled: nothing changes.
  auto off = deform_fragments(ball, grid, {.enabled = false}, {});
  ASSERT_TRUE(off);
  EXPECT_TRUE(off.value().grid.cells[size_t(cap)].tiny);
  EXPECT_EQ(off.value().mesh.vertices, ball.vertices);
}

TEST(DeformFragments, SplitEdgesPushTheCapOutWithoutMovingTheRest) {
  // The cap above on a coarse ball (the remesh has long edges to split): with longest-edge
  // bisection instead of isotropic remeshing, the cap goes and the solid stays valid.
  const double r = 2;
  TriMesh ball = solid(test::translated(test::make_sphere(r, 24, 12), {2.5, 2.5, 3.015 - r}));
  const GridSpec spec = unit_grid(5, 5, 4);
  VoxelGrid grid = sample_voxels(ball, spec, {});
  ASSERT_GT(grid.count_tiny(), 0);
  DeformOptions split;
  split.remesh = RemeshMethod::Split;
  auto out = deform_fragments(ball, grid, split, {});
  ASSERT_TRUE(out) << out.error().message;
  const DeformedModel& d = out.value();
  EXPECT_EQ(d.report.remesh, RemeshMethod::Split);
  EXPECT_GT(d.report.faces_remeshed, 0);
  EXPECT_GT(d.report.faces_after, int64_t(ball.triangles.size()));
  EXPECT_GE(d.report.fragments_moved, 1);
  EXPECT_EQ(d.grid.count_tiny(), 0);
  EXPECT_EQ(d.grid.count_disconnected(), 0);
  // Splitting moves no vertex: every input vertex is still there, at the same place
  // unless Eq. (1) moved it (near a fragment, within its displacement).
  size_t kept = 0;
  for (size_t v = 0; v < ball.vertices.size(); ++v) kept += d.mesh.vertices[v] == ball.vertices[v];
  // (193 of 266 here; isotropic remeshing in its place keeps 121.)
  EXPECT_GT(10 * kept, 6 * ball.vertices.size()) << kept << " of " << ball.vertices.size();
  EXPECT_NEAR(signed_volume(d.mesh), signed_volume(ball), 0.03 * signed_volume(ball));
  expect_valid_solid(d.mesh);
}

// The same cap on a hollow ball whose inner wall is 0.018 below the outer one: the thin
// shell leaves tiny voxels all round, and many of the pushes that would remove them carry
// the outer wall through the inner one. The check around each move's faces must undo
// those (else the final check fails the run) and the solid stays valid.
TEST(DeformFragments, AMoveThatWouldCrossAnotherSheetIsUndone) {
  const double r = 2;
  RawMesh outer = test::make_sphere(r, 64, 32);
  RawMesh inner = test::make_sphere(r - 0.018, 64, 32);
  const auto base = int32_t(outer.vertices.size());
  for (const Vec3& p : inner.vertices) outer.vertices.push_back(p);
  for (const auto& t : inner.triangles) outer.triangles.push_back({t[0] + base, t[2] + base, t[1] + base});  // facing in
  TriMesh hollow = solid(test::translated(std::move(outer), {2.5, 2.5, 3.015 - r}));
  const GridSpec spec = unit_grid(5, 5, 4);
  VoxelGrid grid = sample_voxels(hollow, spec, {});
  const CellIndex cap = spec.cell_index(2, 2, 3);
  ASSERT_TRUE(grid.cells[size_t(cap)].tiny);
  auto out = deform_fragments(hollow, grid, {.max_rounds = 1}, {});  // one round shows it
  ASSERT_TRUE(out) << out.error().message;
  const DeformedModel& d = out.value();
  EXPECT_GE(d.report.fragments_reverted, 1);
  EXPECT_GE(d.report.fragments_moved, 1);
  EXPECT_FALSE(cgal::does_self_intersect(d.mesh));
  expect_valid_solid(d.mesh);
}

TEST(DeformFragments, LeavesOnePieceInADisconnectedVoxel) {
  // A U of 0.25 mm cells: a bar inside voxel row z = 0 with two prongs rising 0.22 into
  // voxel (1,1,1), apart there and joined below: that voxel holds two pieces.
  std::vector<std::array<int, 3>> cells;
  for (int y = 5; y <= 6; ++y) {
    for (int x = 4; x <= 6; ++x)
      for (int z = 2; z <= 3; ++z) cells.push_back({x, y, z});
    cells.push_back({4, y, 4});
    cells.push_back({6, y, 4});
  }
  TriMesh u = solid(test::make_voxel_solid(cells, 0.25, {0.03, -0.1, -0.03}));
  const GridSpec spec = unit_grid(3, 3, 2);
  VoxelGrid grid = sample_voxels(u, spec, {});
  ASSERT_EQ(grid.cells[size_t(spec.cell_index(1, 1, 1))].components, 2);
  ASSERT_EQ(grid.count_disconnected(), 1);
  auto out = deform_fragments(u, grid, {}, {});
  ASSERT_TRUE(out) << out.error().message;
  EXPECT_EQ(out.value().grid.count_disconnected(), 0);
  EXPECT_EQ(out.value().grid.count_tiny(), 0);
  EXPECT_EQ(out.value().grid.cells[size_t(spec.cell_index(1, 1, 1))].components, 1) << "one prong stays";
  EXPECT_FALSE(cgal::does_self_intersect(out.value().mesh));
  expect_valid_solid(out.value().mesh);
}

TEST(DeformFragments, NothingToDoLeavesTheMeshAlone) {
  TriMesh cube = solid(test::make_box({0.5, 0.5, 0.5}, {2.5, 2.5, 2.5}));
  VoxelGrid grid = sample_voxels(cube, unit_grid(3, 3, 3), {});
  ASSERT_EQ(grid.count_tiny() + grid.count_disconnected(), 0);
  auto out = deform_fragments(cube, grid, {}, {});
  ASSERT_TRUE(out);
  EXPECT_EQ(out.value().report.fragments_moved, 0);
  EXPECT_EQ(out.value().mesh.vertices, cube.vertices);
}

}  // namespace
}  // namespace interlock
