// Algorithm 1 on constructed layouts: each reason to pass a part over, the choice by
// contact area, and the passes that let a voxel attach once its neighbour has.
#include <gtest/gtest.h>

#include "interlock/attach_boundary.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

// A grid where the listed cells are non-empty with full contact on every face; the rest
// is outside. Parts are given per cell; unlisted non-empty cells are boundary voxels.
struct Scene {
  VoxelGrid grid;
  VoxelClasses classes;
  PartLayout layout;

  Scene(std::array<int, 3> dims, int parts, std::vector<int8_t> directions) {
    grid.spec.dims = dims;
    grid.cells.resize(size_t(grid.spec.cell_count()));
    classes.roles.assign(grid.cells.size(), CellRole::Outside);
    layout.dims = dims;
    layout.part_count = parts;
    layout.labels.assign(grid.cells.size(), 0);
    layout.solid.assign(grid.cells.size(), 0);
    layout.directions = std::move(directions);
  }
  CellIndex at(int x, int y, int z) const { return layout.index(x, y, z); }
  void cell(int x, int y, int z, PartId part) {
    const CellIndex c = at(x, y, z);
    grid.cells[size_t(c)].type = VoxelType::Full;
    grid.cells[size_t(c)].volume = 1;
    grid.cells[size_t(c)].contact.fill(1);
    classes.roles[size_t(c)] = part > 0 ? CellRole::Internal : CellRole::Boundary;
    layout.labels[size_t(c)] = part;
    layout.solid[size_t(c)] = part > 0;
  }
  void contact(int x, int y, int z, int dir, float f) {
    grid.cells[size_t(at(x, y, z))].contact[size_t(dir)] = f;
  }
};

// Algorithm 1 as the paper gives it: no weak-connection fallback.
AttachOptions paper() {
  AttachOptions o;
  o.weak_fallback = false;
  return o;
}

// Part 1 (0,0) leaves +y; part 2 is (1,1) and (2,1). The voxel (1,0) touches both, part 1
// over a full face, part 2 over 0.3.
Scene later_part_ahead() {
  Scene s({3, 2, 1}, 2, {2, -1});
  s.cell(0, 0, 0, 1);
  s.cell(1, 1, 0, 2);
  s.cell(2, 1, 0, 2);
  s.cell(1, 0, 0, 0);
  s.contact(1, 0, 0, 2, 0.3f);  // towards part 2
  s.contact(1, 1, 0, 3, 0.3f);
  return s;
}

// A voxel between part 1 (left, leaving -x, away from it) and part 2 (right), the last
// part, which never moves; half a face of contact with part 1.
Scene between_two_parts() {
  Scene s({3, 1, 1}, 2, {1, -1});
  s.cell(0, 0, 0, 1);
  s.cell(2, 0, 0, 2);
  s.cell(1, 0, 0, 0);
  s.contact(1, 0, 0, 1, 0.5f);  // towards part 1
  s.contact(0, 0, 0, 0, 0.5f);
  return s;
}

// Part 2 = (3..4), part 1 = (0); boundary voxels (1) and (2), (1) with no contact to part 1
// unless `touching`.
Scene chain_off_the_last_part(bool touching) {
  Scene s({5, 1, 1}, 2, {1, -1});
  s.cell(3, 0, 0, 1);
  s.cell(4, 0, 0, 2);
  s.layout.labels[size_t(s.at(3, 0, 0))] = 2;
  s.cell(0, 0, 0, 1);
  s.cell(1, 0, 0, 0);
  s.cell(2, 0, 0, 0);
  if (!touching) {
    s.contact(1, 0, 0, 1, 0.0f);
    s.contact(0, 0, 0, 0, 0.0f);
  }
  return s;
}

TEST(AttachBoundary, WeakConnectionIsPassedOver) {
  Scene s({3, 1, 1}, 2, {0, -1});
  s.cell(0, 0, 0, 1);
  s.cell(1, 0, 0, 2);
  s.cell(2, 0, 0, 0);
  s.contact(2, 0, 0, 1, 0.03f);  // the face towards part 2 (-x) is barely touched
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, paper());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.rejected.weak_connection, 1);
  ASSERT_EQ(r.unattached.size(), 1u);
  EXPECT_EQ(r.unattached[0], s.at(2, 0, 0));
  EXPECT_EQ(s.layout.labels[size_t(s.at(2, 0, 0))], 0);
}

// The fallback takes what Algorithm 1 leaves over a weak (not a missing) connection.
TEST(AttachBoundary, WeakFallbackAttachesAndCounts) {
  Scene s({4, 1, 1}, 2, {1, -1});  // part 1 leaves -x
  s.cell(0, 0, 0, 1);
  s.cell(1, 0, 0, 2);
  s.cell(2, 0, 0, 0);
  s.cell(3, 0, 0, 0);
  s.contact(2, 0, 0, 1, 0.03f);  // weak towards part 2
  s.contact(3, 0, 0, 1, 0.0f);   // (3) does not touch (2) at all
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, {});
  EXPECT_EQ(r.weak, 1);
  EXPECT_EQ(s.layout.labels[size_t(s.at(2, 0, 0))], 2);
  ASSERT_EQ(r.unattached.size(), 1u);  // no connection is never bridged
  EXPECT_EQ(r.unattached[0], s.at(3, 0, 0));
}

TEST(AttachBoundary, BuildVolumeIsRespected) {
  Scene s({3, 1, 1}, 2, {1, -1});  // part 1 leaves -x, away from the voxel
  s.cell(0, 0, 0, 2);
  s.cell(1, 0, 0, 2);
  s.cell(2, 0, 0, 0);
  s.layout.labels[0] = 1;  // part 1 = (0,0,0), part 2 = (1,0,0); both 1 voxel long
  s.layout.labels[1] = 2;
  AttachOptions o = paper();
  o.build_volume = {1, 1, 1};
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, o);
  EXPECT_EQ(r.rejected.build_volume, 1);
  EXPECT_FALSE(r.ok());
  o.build_volume = {2, 1, 1};
  Scene t = s;
  EXPECT_TRUE(attach_boundary_voxels(t.layout, t.grid, t.classes, o).ok());
}

TEST(AttachBoundary, AVoxelInAnEarlierPartsSweepIsNotGivenToALaterPart) {
  // Part 1 at (0,0) leaves +x. The voxel at (2,0) lies in its way and touches only part 2
  // (the row y = 1): attaching it there would stop part 1.
  Scene s({3, 2, 1}, 2, {0, -1});
  s.cell(0, 0, 0, 1);
  for (int x = 0; x < 3; ++x) s.cell(x, 1, 0, 2);
  s.cell(2, 0, 0, 0);
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, paper());
  EXPECT_EQ(r.rejected.blocks_earlier, 1);
  EXPECT_FALSE(r.ok());
}

TEST(AttachBoundary, AVoxelWithALaterPartAheadGoesElsewhere) {
  // Given to part 1 the voxel would run into (1,1) on the way out, so it goes to part 2.
  Scene s = later_part_ahead();
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, paper());
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.rejected.blocked_ahead, 1);
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 2);
  // The result still comes apart in order.
  EXPECT_TRUE(verify_interlocking(s.layout, {}).removable_directions[0] & (1u << 2));
}

TEST(AttachBoundary, LargestContactAreaWins) {
  Scene s = between_two_parts();
  Scene t = s;
  ASSERT_TRUE(attach_boundary_voxels(s.layout, s.grid, s.classes, paper()).ok());
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 2);
  // With the contacts the other way round it goes to part 1.
  t.contact(1, 0, 0, 1, 1.0f);
  t.contact(0, 0, 0, 0, 1.0f);
  t.contact(1, 0, 0, 0, 0.4f);
  t.contact(2, 0, 0, 1, 0.4f);
  ASSERT_TRUE(attach_boundary_voxels(t.layout, t.grid, t.classes, paper()).ok());
  EXPECT_EQ(t.layout.labels[size_t(t.at(1, 0, 0))], 1);
}

TEST(AttachBoundary, LaterPassesReachVoxelsBehindOthers) {
  // A chain of boundary voxels off the last part: cell order visits the far end first, so
  // it can only attach after its neighbour did, in a later pass ((1) does not touch part 1:
  // it must come from the right).
  Scene s = chain_off_the_last_part(false);
  const AttachReport r = attach_boundary_voxels(s.layout, s.grid, s.classes, paper());
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.passes, 2);
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 2);
  EXPECT_EQ(s.layout.labels[size_t(s.at(2, 0, 0))], 2);
}

// Algorithm 1 after the planned attachment: `plan` gives (voxel, its owner) pairs.
AttachReport attach_as_planned(Scene& s, const std::vector<std::pair<CellIndex, CellIndex>>& plan) {
  std::vector<CellIndex> owner(s.layout.labels.size(), -1);
  for (const auto& [voxel, by] : plan) owner[size_t(voxel)] = by;
  AttachOptions o = paper();
  o.owner = &owner;
  return attach_boundary_voxels(s.layout, s.grid, s.classes, o);
}

TEST(AttachBoundary, ThePlannedOwnersPartComesFirst) {
  // By area the voxel goes to part 2 (LargestContactAreaWins); planned with part 1's cell
  // (the reach round's owner) it joins part 1.
  Scene s = between_two_parts();
  const AttachReport r = attach_as_planned(s, {{s.at(1, 0, 0), s.at(0, 0, 0)}});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.by_owner, 1);
  EXPECT_EQ(r.attached, 1);
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 1);
}

TEST(AttachBoundary, AnOwnersPartThatMayNotTakeAVoxelLeavesItToAlgorithm1) {
  // The voxel planned for part 1, which could not leave with it: Algorithm 1 gives it to
  // part 2.
  Scene s = later_part_ahead();
  const AttachReport r = attach_as_planned(s, {{s.at(1, 0, 0), s.at(0, 0, 0)}});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.by_owner, 0);
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 2);
}

TEST(AttachBoundary, PlannedVoxelsBehindOthersJoinInLaterPasses) {
  // The chain planned for part 2, (1) touching part 1 over a full face: (1) waits for (2).
  Scene s = chain_off_the_last_part(true);
  const AttachReport r = attach_as_planned(s, {{s.at(1, 0, 0), s.at(3, 0, 0)}, {s.at(2, 0, 0), s.at(3, 0, 0)}});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.by_owner, 2);
  EXPECT_EQ(s.layout.labels[size_t(s.at(1, 0, 0))], 2);  // by area it would join part 1
  EXPECT_EQ(s.layout.labels[size_t(s.at(2, 0, 0))], 2);
}

}  // namespace
}  // namespace interlock
