// The automatic part count's schedule: the lower bound from the boxes' volumes, the
// counts it climbs through after failures and the thin-wall grid, exact on constructed cases.
#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace interlock
