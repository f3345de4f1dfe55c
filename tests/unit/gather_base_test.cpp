// The base's stray cells gathered into its neighbours: fitting windows exact on boxes,
// gathered layouts verified and within the volume, failures leave the layout as it was.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/extract_parts.h"
#include "interlock/verify_interlocking.h"
#include "stages/gather_base.h"
#include "support/fixtures.h"

namespace interlock::detail {
namespace {

std::vector<MaterialBox> unit_boxes(const std::array<int, 3>& dims) { return test::unit_cell_boxes(dims); }

TEST(FittingWindows, LargestWindowOfAFullGrid) {
  const std::array<int, 3> dims{6, 4, 2};
  const std::vector<uint8_t> mask(48, 1);
  // Limits 4, 3, 5 in any axis order against sides 6, 4, 2: only x is too long (6 > 5),
  // so the best window is 5 x 4 x 2 cells.
  const auto windows = fitting_windows(dims, mask, unit_boxes(dims), {4, 3, 5}, 0);
  ASSERT_FALSE(windows.empty());
  EXPECT_EQ(windows.front().count, 5 * 4 * 2);
  for (const CellWindow& w : windows) {
    std::array<int, 3> e{w.hi[0] - w.lo[0], w.hi[1] - w.lo[1], w.hi[2] - w.lo[2]};
    std::sort(e.begin(), e.end());
    EXPECT_LE(e[0], 3);
    EXPECT_LE(e[1], 4);
    EXPECT_LE(e[2], 5);
  }
  // Counts never rise along the list.
  for (size_t i = 1; i < windows.size(); ++i) EXPECT_LE(windows[i].count, windows[i - 1].count);
}

TEST(FittingWindows, BoxesReachingPastTheirVoxelShortenTheWindow) {
  const std::array<int, 3> dims{5, 1, 1};
  std::vector<MaterialBox> boxes = unit_boxes(dims);
  boxes[4].hi.x = 6.5;  // the last cell brings material 1.5 voxels beyond its own
  const auto windows = fitting_windows(dims, std::vector<uint8_t>(5, 1), boxes, {5, 5, 5}, 0);
  ASSERT_FALSE(windows.empty());
  EXPECT_EQ(windows.front().count, 4);  // cells 0..3; 1..4 would be 5.5 long
  EXPECT_EQ(windows.front().lo[0], 0);
}

TEST(GreedyWindowCover, ExactCountsOnConstructedMasks) {
  const std::array<int, 3> dims{4, 4, 4};
  const std::vector<MaterialBox> boxes = unit_boxes(dims);
  const std::vector<uint8_t> full(64, 1);
  EXPECT_EQ(greedy_window_cover(dims, full, boxes, {2, 2, 2}, 0, 100), 8);
  EXPECT_EQ(greedy_window_cover(dims, full, boxes, {4, 4, 2}, 0, 100), 2);
  EXPECT_EQ(greedy_window_cover(dims, full, boxes, {4, 4, 4}, 0, 100), 1);
  // It stops one past at_most.
  EXPECT_EQ(greedy_window_cover(dims, full, boxes, {2, 2, 2}, 0, 3), 4);
  // Two opposite corner cells: one window cannot span them, two do.
  std::vector<uint8_t> corners(64, 0);
  corners[0] = corners[63] = 1;
  EXPECT_EQ(greedy_window_cover(dims, corners, boxes, {3, 3, 3}, 0, 100), 2);
  EXPECT_EQ(greedy_window_cover(dims, std::vector<uint8_t>(64, 0), boxes, {1, 1, 1}, 0, 100), 0);
}

// The slab cover: exact counts on the same masks, the limits lying along any axis, a cell
// too wide for any window, and a ball, where the greedy cover's largest windows leave ragged
// remains but the eight octants fit.
TEST(GuillotineWindowCover, ExactCountsAndTheOctantsOfABall) {
  const std::array<int, 3> dims{4, 4, 4};
  std::vector<MaterialBox> boxes = unit_boxes(dims);
  const std::vector<uint8_t> full(64, 1);
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {2, 2, 2}, 0), 8);
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {4, 4, 2}, 0), 2);
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {2, 4, 4}, 0), 2);  // the thin side along any axis
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {4, 4, 4}, 0), 1);
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {3, 3, 3}, 0), 8);  // 3 + 1 per axis
  EXPECT_EQ(guillotine_window_cover(dims, std::vector<uint8_t>(64, 0), boxes, {1, 1, 1}, 0), 0);
  std::vector<uint8_t> corners(64, 0);
  corners[0] = corners[63] = 1;
  EXPECT_EQ(guillotine_window_cover(dims, corners, boxes, {3, 3, 3}, 0), 2);
  // A cell whose material reaches 3 voxels along x: no window of 2 holds it.
  boxes[5].hi.x = boxes[5].lo.x + 3;
  EXPECT_GT(guillotine_window_cover(dims, full, boxes, {2, 2, 2}, 0), 1000);
  EXPECT_EQ(guillotine_window_cover(dims, full, boxes, {3, 2, 2}, 0), 8);  // x 0-2 | 3, slabs of 2 in y and z
  // Every cell 3 voxels tall into windows 2 tall: cut along x first, each of the 8 slabs
  // has no cover along z, and the count stays "none" (the slabs' sum must not overflow
  // into a negative count).
  const std::array<int, 3> bar{16, 2, 2};
  std::vector<MaterialBox> tall = unit_boxes(bar);
  for (MaterialBox& b : tall) b.hi.z = b.lo.z + 3;
  EXPECT_GT(guillotine_window_cover(bar, std::vector<uint8_t>(64, 1), tall, {2, 2, 2}, 0), 1000);
  // A ball of diameter 12 voxels into boxes of 6.6: the octants (6 voxels a side) fit.
  const int n = 12;
  const std::array<int, 3> bd{n, n, n};
  const std::vector<uint8_t> ball = test::ball_cells(n, 6);
  const std::vector<MaterialBox> bb = unit_boxes(bd);
  EXPECT_EQ(guillotine_window_cover(bd, ball, bb, {6.6, 6.6, 6.6}, 1e-3), 8);
  EXPECT_GT(greedy_window_cover(bd, ball, bb, {6.6, 6.6, 6.6}, 1e-3, 100), 9);  // why the slab cover exists
}

// Layouts from the search on a cube (4 and 6 parts, 20 seeds each), each
// with a volume its base misses by one voxel
// along its longest side while every other part fits: a gathered layout verifies with
// the volume; a refused one is unchanged.
TEST(GatherBase, GatheredBasesFitAndVerify) {
  const std::array<int, 3> dims{6, 6, 6};
  const std::vector<MaterialBox> boxes = unit_boxes(dims);
  int gathered = 0, cases = 0;
  for (uint64_t run = 0; run < 40; ++run) {
    ExtractOptions o;
    o.parts = run % 2 ? 6 : 4;
    o.seed = 1 + run / 2;
    auto r = extract_parts(dims, std::vector<uint8_t>(216, 1), o);
    ASSERT_TRUE(r) << r.error().message;
    PartLayout layout = r.value().layout;
    const PartId base = PartId(layout.part_count);
    std::vector<MaterialBox> part(size_t(layout.part_count) + 1);
    for (size_t c = 0; c < layout.labels.size(); ++c) part[layout.labels[c]].add(boxes[c]);
    auto sorted = [](const MaterialBox& b) {
      std::array<double, 3> e{b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z};
      std::sort(e.begin(), e.end());
      return e;
    };
    std::array<double, 3> limit = sorted(part[base]);
    limit[2] -= 1;
    bool others_fit = true;
    for (int k = 1; k < base; ++k) others_fit = others_fit && fits_build_volume(part[size_t(k)], limit, 0);
    if (!others_fit || limit[2] < 1) continue;
    ++cases;
    GatherLimits limits;
    limits.limit = limit;
    limits.max_cells = 216;
    SearchClock clock;  // the work is counted: the window scan, and a verifier call per move
    limits.clock = &clock;
    const PartLayout before = layout;
    if (gather_base(layout, base, boxes, limits)) {
      ++gathered;
      int64_t moved = 0;
      for (size_t c = 0; c < layout.labels.size(); ++c) moved += layout.labels[c] != before.labels[c];
      EXPECT_GE(clock.units(), 216 / 2 + moved * 216) << "run " << run;
      VerifyOptions v;
      v.build_volume = {int(limit[0]), int(limit[1]), int(limit[2])};
      const VerifyReport report = verify_interlocking(layout, v);
      EXPECT_TRUE(report.ok) << "run " << run << ": " << (report.failures.empty() ? "" : report.failures[0].message);
      // Only base cells moved, and only into other parts.
      for (size_t c = 0; c < layout.labels.size(); ++c)
        if (layout.labels[c] != before.labels[c]) {
          EXPECT_EQ(before.labels[c], base);
          EXPECT_NE(layout.labels[c], 0);
        }
    } else {
      EXPECT_EQ(layout.labels, before.labels) << "run " << run;
    }
  }
  ASSERT_GT(cases, 0);
  EXPECT_GT(gathered, 0) << "of " << cases;
}

TEST(GatherBase, TooManyStrayCellsIsRefusedUnchanged) {
  const std::array<int, 3> dims{6, 6, 6};
  ExtractOptions o;
  o.parts = 4;
  auto r = extract_parts(dims, std::vector<uint8_t>(216, 1), o);
  ASSERT_TRUE(r);
  PartLayout layout = r.value().layout;
  const PartLayout before = layout;
  GatherLimits limits;
  limits.limit = {2, 2, 2};
  limits.max_cells = 3;
  EXPECT_FALSE(gather_base(layout, PartId(4), unit_boxes(dims), limits));
  EXPECT_EQ(layout.labels, before.labels);
}

}  // namespace
}  // namespace interlock::detail
