// MoveCheck (stages/move_check.h): it rejects only moves the exact verifier rejects, and it
// does reject the common ones, on hand-made layouts and on every single voxel move of
// extracted layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "interlock/extract_parts.h"
#include "interlock/verify_interlocking.h"
#include "stages/move_check.h"

namespace interlock {
namespace {

/// A 3 x 2 x 1 layout: row y = 0 from `row0`, row y = 1 from `row1`; part 1 leaves along
/// `dir1`, part 2 is the base.
PartLayout two_rows(std::array<PartId, 3> row0, std::array<PartId, 3> row1, int8_t dir1) {
  PartLayout l;
  l.dims = {3, 2, 1};
  l.part_count = 2;
  l.labels = {row0[0], row0[1], row0[2], row1[0], row1[1], row1[2]};
  l.solid.assign(6, 1);
  l.directions = {dir1, -1};
  return l;
}

int64_t part_size(const PartLayout& l, PartId p) { return std::count(l.labels.begin(), l.labels.end(), p); }

/// Moves cell c to part `to`; whether MoveCheck rejects it and whether the verifier passes.
std::pair<bool, bool> try_move(PartLayout l, CellIndex c, PartId to) {
  const PartId from = l.labels[size_t(c)];
  const int64_t from_size = part_size(l, from);
  l.labels[size_t(c)] = to;
  detail::MoveCheck check;
  VerifyOptions v;
  return {check.breaks(l, c, from, to, from_size), verify_interlocking(l, v).ok};
}

TEST(MoveCheck, HandMadeMovesThatBreakAPartOrARemoval) {
  VerifyOptions v;
  // Part 1 the bottom row leaving along -y, part 2 the top row: valid as it is.
  const PartLayout rows = two_rows({1, 1, 1}, {2, 2, 2}, 3);
  ASSERT_TRUE(verify_interlocking(rows, v).ok);
  // The middle of part 1 to part 2: part 1 falls in two.
  EXPECT_EQ(try_move(rows, rows.index(1, 0, 0), 2), std::make_pair(true, false));
  // Part 1 of the bottom-left two cells leaving along -x, the rest part 2.
  const PartLayout corner = two_rows({1, 1, 2}, {2, 2, 2}, 1);
  ASSERT_TRUE(verify_interlocking(corner, v).ok);
  // Its left cell to part 2: part 2 now lies ahead of part 1's other cell along -x.
  EXPECT_EQ(try_move(corner, corner.index(0, 0, 0), 2), std::make_pair(true, false));
  // A cell given to a part it does not touch: part 2 falls in two.
  const PartLayout apart = two_rows({1, 1, 1}, {1, 2, 2}, 3);
  EXPECT_EQ(try_move(apart, apart.index(0, 0, 0), 2), std::make_pair(true, false));
}

// Every move of one voxel to a neighbouring part on extracted layouts (a build volume and
// group size 3, and none at group size 4): whenever the check says the move breaks, the
// verifier fails too, and both kinds of moves occur.
TEST(MoveCheck, RejectsNoMoveTheVerifierAccepts) {
  struct Case {
    std::array<int, 3> dims, build_volume;
    int parts, group_size;
  };
  const Case cases[] = {{{6, 6, 5}, {4, 4, 5}, 6, 3}, {{6, 6, 6}, {0, 0, 0}, 8, 3}, {{5, 5, 5}, {0, 0, 0}, 6, 4}};
  int64_t rejected = 0, accepted = 0, tried = 0;
  for (const Case& k : cases)
    for (uint64_t seed = 1; seed <= 2; ++seed) {
      ExtractOptions o;
      o.parts = k.parts;
      o.group_size = k.group_size;
      o.build_volume = k.build_volume;
      o.seed = seed;
      o.time_limit_s = 600;
      const std::vector<uint8_t> domain(size_t(k.dims[0]) * k.dims[1] * k.dims[2], 1);
      auto r = extract_parts(k.dims, domain, o);
      ASSERT_TRUE(r) << r.error().message;
      PartLayout l = r.value().layout;
      VerifyOptions v;
      v.group_size = k.group_size;
      v.build_volume = k.build_volume;
      ASSERT_TRUE(verify_interlocking(l, v).ok);
      detail::MoveCheck check;
      for (CellIndex c = 0; c < CellIndex(l.labels.size()); ++c)
        for (int d = 0; d < 6; ++d) {
          const CellIndex q = l.neighbour(c, d);
          const PartId from = l.labels[size_t(c)], to = q >= 0 ? l.labels[size_t(q)] : PartId(0);
          if (from == 0 || to == 0 || to == from) continue;
          const int64_t from_size = part_size(l, from);
          l.labels[size_t(c)] = to;
          const bool breaks = check.breaks(l, c, from, to, from_size);
          const bool ok = verify_interlocking(l, v).ok;
          l.labels[size_t(c)] = from;
          ++tried;
          rejected += breaks;
          accepted += ok;
          EXPECT_FALSE(breaks && ok) << "cell " << c << " from " << from << " to " << to << ", seed " << seed;
        }
    }
  EXPECT_GT(rejected, tried / 4) << tried << " moves";
  EXPECT_GT(accepted, 0) << tried << " moves";
}

}  // namespace
}  // namespace interlock
