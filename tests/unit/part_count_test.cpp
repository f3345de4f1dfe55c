// The automatic part count's schedule: the lower bounds (the boxes' volumes, cells no part
// can hold two of), the
// counts it climbs through after failures and the thin-wall grid, exact on constructed cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "interlock/part_count_bound.h"
#include "interlock/pipeline.h"

namespace interlock {
namespace {

/// Every count the schedule tries from `first` when each one fails.
std::vector<int> climb(int first, int cap) {
  std::vector<int> counts{first};
  for (int next = next_auto_count(first, cap); next > counts.back(); next = next_auto_count(next, cap))
    counts.push_back(next);
  return counts;
}

TEST(PartCount, CountsClimbByHalfAsManyAgainUpToTheCap) {
  EXPECT_EQ(climb(4, 30), (std::vector<int>{4, 6, 9, 14, 21, 30}));
  EXPECT_EQ(climb(4, PipelineOptions{}.max_auto_parts), (std::vector<int>{4, 6, 9, 14, 21, 32, 45}));
  EXPECT_EQ(climb(2, 30), (std::vector<int>{2, 3, 5, 8, 12, 18, 27, 30}));
  EXPECT_EQ(climb(5, 30), (std::vector<int>{5, 8, 12, 18, 27, 30}));
  // The cap (two internal voxels per part, or --parts' automatic maximum) is tried last.
  EXPECT_EQ(climb(5, 7), (std::vector<int>{5, 7}));
  EXPECT_EQ(climb(6, 6), (std::vector<int>{6}));
  // A first count above the cap has no next one.
  EXPECT_EQ(climb(9, 4), (std::vector<int>{9}));
}

TEST(PartCount, CountsBelowTheBoundAreSkippedAlongTheSameClimb) {
  // The bar into 110 mm cubes: the climb from 2 is 2, 3, 5, 8; a bound of 4 starts it at 5.
  EXPECT_EQ(first_count_from(2, 4, 45), 5);
  EXPECT_EQ(first_count_from(2, 5, 45), 5);
  EXPECT_EQ(first_count_from(2, 2, 45), 2);  // nothing ruled out
  EXPECT_EQ(first_count_from(6, 8, 45), 9);  // the ball at 300 mm: 6 ruled out, 9 next
  // A bound over the grid's cap still reaches the bound (the count then fails there).
  EXPECT_EQ(first_count_from(4, 7, 6), 7);
}

TEST(PartCount, LowerBoundIsTheRatioOfTheSortedBoxes) {
  PipelineResult r;
  PipelineOptions o;
  o.build_volume_mm = {170, 170, 170};
  r.input.bbox_mm = {{0, 0, 0}, {300, 200, 100}};
  EXPECT_EQ(smallest_part_count(r, o), 3);  // 300/170 x 200/170 x 1 = 2.08
  o.build_volume_mm = {250, 210, 100};      // sorted: 300/250 x 200/210 (1) x 100/100 (1)
  EXPECT_EQ(smallest_part_count(r, o), 2);
  r.input.bbox_mm = {{0, 0, 0}, {300, 300, 300}};
  o.build_volume_mm = {170, 170, 170};
  EXPECT_EQ(smallest_part_count(r, o), 6);  // 1.765^3 = 5.5
}

/// Full cells of `size` mm in a grid of `dims`, where `solid` says: their boxes, as the
/// verifier's material boxes.
std::vector<MaterialBox> solid_cells(const std::array<int, 3>& dims, double size, bool (*solid)(int, int, int)) {
  const size_t cells = size_t(dims[0]) * size_t(dims[1]) * size_t(dims[2]);
  std::vector<MaterialBox> m(cells);
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
        if (solid(x, y, z)) {
          MaterialBox& b = m[size_t((z * dims[1] + y) * dims[0] + x)];
          b.add(Vec3{x * size, y * size, z * size});
          b.add(Vec3{(x + 1) * size, (y + 1) * size, (z + 1) * size});
        }
  return m;
}

/// No two of `cells` fit `volume` together: what makes them a lower bound.
void expect_pairwise_apart(const std::vector<CellIndex>& cells, const std::vector<MaterialBox>& material,
                           const std::array<double, 3>& volume) {
  for (size_t i = 0; i < cells.size(); ++i)
    for (size_t j = i + 1; j < cells.size(); ++j) {
      MaterialBox u = material[size_t(cells[i])];
      u.add(material[size_t(cells[j])]);
      EXPECT_FALSE(fits_build_volume(u, volume)) << cells[i] << " " << cells[j];
    }
}

TEST(PartCount, CellsPairwiseApartProveALowerBound) {
  // A 200 x 120 x 100 mm bar of 10 mm cells into 110 mm cubes: its four corner columns of
  // the 200 x 120 face lie pairwise more than 110 mm apart along x or y (the box volumes
  // only say 1.98, so 2).
  const std::array<int, 3> dims{20, 12, 10};
  const auto bar = solid_cells(dims, 10, [](int, int, int) { return true; });
  const std::vector<CellIndex> apart = cells_pairwise_apart(dims, bar, {110, 110, 110}, 45);
  EXPECT_EQ(apart.size(), 4u);
  expect_pairwise_apart(apart, bar, {110, 110, 110});
  // Four is the most: along x two cells at most lie over 100 mm apart (centres 5..195 mm),
  // along y two (5 and 115), along z none. Turned on its side the same.
  const std::array<int, 3> turned{12, 20, 10};
  EXPECT_EQ(cells_pairwise_apart(turned, solid_cells(turned, 10, [](int, int, int) { return true; }), {110, 110, 110}, 45)
                .size(),
            4u);
  // A volume that holds 200 x 120 but not 100 as well (sorted: 100 fits 110, 120 the 210,
  // 200 the 250): one part could hold it all.
  EXPECT_EQ(cells_pairwise_apart(dims, bar, {250, 210, 110}, 45).size(), 1u);
  // 190 x 130 x 110: only the 200 mm side is too long, by a cell: its two ends.
  EXPECT_EQ(cells_pairwise_apart(dims, bar, {190, 130, 110}, 45).size(), 2u);
  // At most `at_most` + 1; nothing without a build volume or with a mismatched grid.
  EXPECT_EQ(cells_pairwise_apart(dims, bar, {110, 110, 110}, 2).size(), 3u);
  EXPECT_TRUE(cells_pairwise_apart(dims, bar, {0, 0, 0}, 45).empty());
  EXPECT_TRUE(cells_pairwise_apart({3, 3, 3}, bar, {110, 110, 110}, 45).empty());
  // A square frame 300 mm across with a 30 mm rim, into 110 mm cubes: its four corners and
  // the middles of its four sides lie pairwise over 110 mm apart, and no ninth cell can (each
  // side holds three positions over 100 mm apart, the corners shared): 8.
  const std::array<int, 3> ring{30, 30, 1};
  const auto frame = solid_cells(ring, 10, [](int x, int y, int) { return x < 3 || y < 3 || x >= 27 || y >= 27; });
  const std::vector<CellIndex> rim = cells_pairwise_apart(ring, frame, {110, 110, 110}, 45);
  EXPECT_EQ(rim.size(), 8u);
  expect_pairwise_apart(rim, frame, {110, 110, 110});
}

TEST(PartCount, ThinWallGridHasVoxelsOfVolumeOverArea) {
  // A 300 x 300 x 10 mm plate: V = 900,000, A = 2 x 90,000 + 4 x 300 x 10 = 192,000:
  // V/A = 4.6875 mm (half its thickness), 64 voxels along 300 mm.
  EXPECT_EQ(thin_wall_resolution(300, 900000, 192000), 64);
  // A cube of 100 mm: V/A = 100/6: 6 voxels (never finer than the ladder's 24).
  EXPECT_EQ(thin_wall_resolution(100, 1e6, 6e4), 6);
  // Exactly 60 stays 60 (no rounding up past an integer ratio).
  EXPECT_EQ(thin_wall_resolution(300, 500, 100), 60);
  // No volume or area: no grid.
  EXPECT_EQ(thin_wall_resolution(300, 0, 100), 0);
  EXPECT_EQ(thin_wall_resolution(300, 100, 0), 0);
}

// The error line of an automatic count that found nothing names the attempt that came
// closest: the fewest voxels left by an attachment, first of equals; no note when no
// attempt got to the attachment.
TEST(PartCount, TheClosestAttemptIsTheOneThatLeftFewestVoxels) {
  using T = PipelineResult::CountTried;
  const auto left = [](int parts, int resolution, int64_t unattached) {
    return T{parts, resolution, "could not be attached", unattached, 2, false};
  };
  const std::vector<T> tried{{5, 12, "the internal voxels need more than 6 boxes of the build volume"},
                             left(18, 12, 12),
                             left(27, 12, 1),
                             left(27, 18, 7),
                             left(30, 18, 1),
                             {30, 24, "no interlocking layout of 30 parts found in 1.1 s"}};
  EXPECT_EQ(closest_attempt(tried), &tried[2]);
  EXPECT_EQ(closest_attempt_note(tried),
            "the closest: 27 parts at resolution 12 left 1 voxel unattached (--parts 27 --resolution 12 with a "
            "longer --time-limit may split it)");
  const std::vector<T> later{tried[1], tried[3]};
  EXPECT_EQ(closest_attempt_note(later),
            "the closest: 27 parts at resolution 18 left 7 voxels unattached (--parts 27 --resolution 18 with a "
            "longer --time-limit may split it)");
  EXPECT_EQ(closest_attempt(std::vector<T>{tried[0], tried[5]}), nullptr);
  EXPECT_EQ(closest_attempt_note({tried[0], tried[5]}), "");
  EXPECT_EQ(closest_attempt_note({}), "");
}

// How far a model is from fitting pairs the sorted sides: a 300 x 100 x 70 mm model into a
// 200 x 50 x 280 mm volume misses most on its shortest side (70 against 50), not on its
// longest (300 against 280) nor axis by axis (100 against 50).
TEST(PartCount, HowFarTheModelIsFromFittingPairsTheSortedSides) {
  EXPECT_EQ(size_over_volume_note({300, 100, 70}, {200, 50, 280}),
            "the model's sides are up to 1.4 times the build volume's (70 mm against 50 mm)");
  EXPECT_EQ(size_over_volume_note({420, 390, 330}, {170, 170, 170}),
            "the model's sides are up to 2.5 times the build volume's (420 mm against 170 mm)");
  EXPECT_EQ(size_over_volume_note({0, 0, 0}, {170, 170, 170}), "");
  EXPECT_EQ(size_over_volume_note({100, 100, 100}, {0, 0, 0}), "");
}

}  // namespace
}  // namespace interlock
