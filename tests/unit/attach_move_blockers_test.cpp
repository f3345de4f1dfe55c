// A voxel the attachment left because other voxels stand in its way: they move to other
// parts and it joins (move_blockers_for_unattached); the result verifies, or nothing
// changes.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/attach_boundary.h"
#include "interlock/extract_parts.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

// A 5^3 cube of internal voxels in parts, in a 7^3 grid whose face-adjacent shell (the
// cells beside the cube's faces) is boundary voxels, each face of contact full unless
// weakened.
struct ShellScene {
  VoxelGrid grid;
  VoxelClasses classes;
  PartLayout layout;
  static constexpr int n = 7;

  ShellScene(const PartLayout& cube) {
    grid.spec.dims = {n, n, n};
    grid.cells.resize(size_t(n * n * n));
    classes.roles.assign(grid.cells.size(), CellRole::Outside);
    layout.dims = {n, n, n};
    layout.part_count = cube.part_count;
    layout.directions = cube.directions;
    layout.labels.assign(grid.cells.size(), 0);
    layout.solid.assign(grid.cells.size(), 0);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const int out = (x == 0 || x == n - 1) + (y == 0 || y == n - 1) + (z == 0 || z == n - 1);
          if (out > 1) continue;  // edges and corners of the shell: outside
          const CellIndex c = layout.index(x, y, z);
          VoxelShape& v = grid.cells[size_t(c)];
          v.type = VoxelType::Full;
          v.volume = 1;
          v.contact.fill(1);
          if (out == 0) {
            classes.roles[size_t(c)] = CellRole::Internal;
            layout.solid[size_t(c)] = 1;
            layout.labels[size_t(c)] = cube.labels[size_t(((z - 1) * 5 + (y - 1)) * 5 + (x - 1))];
          } else {
            classes.roles[size_t(c)] = CellRole::Boundary;
          }
        }
  }
};

int64_t unlabelled(const ShellScene& s) {
  int64_t k = 0;
  for (size_t c = 0; c < s.layout.labels.size(); ++c) k += s.layout.labels[c] == 0 && s.classes.roles[c] != CellRole::Outside;
  return k;
}

// Without a build volume, and with one the cube fits but not every part with its shell
// voxels (each cell's material its unit box, in mm): then a part's cells outside its window
// are among what moves.
// `left_after`: per seed that left voxels, how many the moves leave.
void placed_voxels_verify(double volume, uint64_t seeds, int sideways, int& with_leftovers, int& fewer,
                          std::vector<int64_t>* left_after = nullptr) {
  AttachOptions attach;
  attach.weak_fallback = false;
  std::vector<MaterialBox> boxes;
  for (int z = 0; z < ShellScene::n; ++z)
    for (int y = 0; y < ShellScene::n; ++y)
      for (int x = 0; x < ShellScene::n; ++x) boxes.push_back({Vec3{double(x), double(y), double(z)}, Vec3{x + 1.0, y + 1.0, z + 1.0}});
  VerifyOptions verify;
  if (volume > 0) {
    attach.build_volume_mm = verify.build_volume_mm = {volume, volume, volume};
    attach.material = verify.material = &boxes;
  }
  for (uint64_t seed = 1; seed <= seeds; ++seed) {
    ExtractOptions o;
    o.parts = 6;
    o.seed = seed;
    auto r = extract_parts({5, 5, 5}, std::vector<uint8_t>(125, 1), o);
    ASSERT_TRUE(r) << r.error().message;
    ShellScene s(r.value().layout);
    AttachReport report = attach_boundary_voxels(s.layout, s.grid, s.classes, attach);
    if (report.ok()) continue;
    ++with_leftovers;
    ASSERT_TRUE(verify_interlocking(s.layout, verify).ok) << "seed " << seed;
    const PartLayout before = s.layout;
    std::vector<CellIndex> left = report.unattached;
    const int64_t n = move_blockers_for_unattached(s.layout, s.grid, s.classes, attach, verify, 30, sideways, left);
    if (left_after) left_after->push_back(int64_t(left.size()));
    // What it says is left is what is left, and never more than before.
    EXPECT_EQ(int64_t(left.size()), unlabelled(s)) << "seed " << seed;
    EXPECT_EQ(n, int64_t(report.unattached.size()) - int64_t(left.size()));
    EXPECT_GE(n, 0);
    for (size_t c = 0; c < s.layout.labels.size(); ++c)
      if (s.layout.solid[c]) {
        EXPECT_NE(s.layout.labels[c], 0) << "seed " << seed << ": an internal voxel dropped";
      }
    if (n > 0) {
      ++fewer;
      const VerifyReport v = verify_interlocking(s.layout, verify);
      EXPECT_TRUE(v.ok) << "seed " << seed << ": " << (v.failures.empty() ? "" : v.failures[0].message);
    } else {
      EXPECT_EQ(s.layout.labels, before.labels) << "seed " << seed;
    }
    // A refusal from the caller's own check changes nothing.
    ShellScene t = s;
    t.layout = before;
    std::vector<CellIndex> left2 = report.unattached;
    EXPECT_EQ(move_blockers_for_unattached(t.layout, t.grid, t.classes, attach, verify, 30, sideways, left2,
                                           [](const PartLayout&) { return false; }),
              0);
    EXPECT_EQ(t.layout.labels, before.labels);
  }
}

TEST(MoveBlockersForUnattached, PlacedVoxelsVerifyAndRefusalsChangeNothing) {
  // Seeds 1-40 without a volume leave voxels once (seed 29), which then all join.
  int with_leftovers = 0, fewer = 0;
  placed_voxels_verify(0, 40, 0, with_leftovers, fewer);
  EXPECT_EQ(with_leftovers, 1);
  EXPECT_EQ(fewer, 1);
  // With the volume every seed leaves some, and every one fewer after the moves.
  with_leftovers = fewer = 0;
  placed_voxels_verify(5.5, 16, 0, with_leftovers, fewer);
  EXPECT_EQ(with_leftovers, 16);
  EXPECT_EQ(fewer, 16);
}

// Sideways moves (as many left, but others) once the plain moves are stuck, kept only when
// the moves after them end below that: never more left than without them, and on these
// cubes (the volume, seeds 1-40) fewer on exactly four seeds (2, 37, 38, 39), where each
// further sideways move allowed may place more. Every layout still verifies, and a
// result with none fewer changes nothing (the checks inside placed_voxels_verify).
TEST(MoveBlockersForUnattached, SidewaysMovesNeverLeaveMore) {
  std::vector<std::vector<int64_t>> left(3);
  for (int sideways : {0, 1, 4}) {
    int with_leftovers = 0, fewer = 0;
    placed_voxels_verify(5.5, 40, sideways, with_leftovers, fewer, &left[size_t(sideways == 4 ? 2 : sideways)]);
    EXPECT_EQ(with_leftovers, 40);
    EXPECT_EQ(fewer, 40);
  }
  ASSERT_EQ(left[0].size(), 40u);
  ASSERT_EQ(left[1].size(), 40u);
  ASSERT_EQ(left[2].size(), 40u);
  std::vector<int> better;
  int64_t sum[3] = {0, 0, 0};
  for (size_t i = 0; i < 40; ++i) {
    EXPECT_LE(left[1][i], left[0][i]) << "seed " << i + 1;
    EXPECT_LE(left[2][i], left[1][i]) << "seed " << i + 1;
    if (left[1][i] < left[0][i]) better.push_back(int(i + 1));
    for (int k = 0; k < 3; ++k) sum[k] += left[size_t(k)][i];
  }
  EXPECT_EQ(better, (std::vector<int>{2, 37, 38, 39}));
  EXPECT_EQ(sum[0], 398);
  EXPECT_EQ(sum[1], 374);
  EXPECT_EQ(sum[2], 365);
}

}  // namespace
}  // namespace interlock
