// Recursive interlocking extraction on pure voxel shapes: every result verified, seeded.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "interlock/extract_parts.h"
#include "interlock/timer.h"
#include "interlock/verify_interlocking.h"
#include "stages/gather_base.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

std::vector<uint8_t> box_domain(std::array<int, 3> dims) { return std::vector<uint8_t>(size_t(dims[0]) * dims[1] * dims[2], 1); }

void expect_extracts(const std::array<int, 3>& dims, const std::vector<uint8_t>& domain, int parts, int group_size,
                     int seeds = 5, std::array<int, 3> build_volume = {0, 0, 0}) {
  for (uint64_t seed = 1; seed <= uint64_t(test::seeds_for_run(seeds)); ++seed) {
    ExtractOptions o;
    o.parts = parts;
    o.group_size = group_size;
    o.seed = seed;
    o.build_volume = build_volume;
    // The seeded search ends by its restart count, not the clock: a loaded or sanitized
    // machine takes longer for the same result (CI under ASan ran out of 20 s once).
    o.time_limit_s = 600;
    auto r = extract_parts(dims, domain, o);
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.error().message;
    const PartLayout& layout = r.value().layout;
    EXPECT_EQ(layout.part_count, parts);
    VerifyOptions v;
    v.group_size = group_size;
    v.build_volume = build_volume;
    const VerifyReport report = verify_interlocking(layout, v);
    EXPECT_TRUE(report.ok) << "seed " << seed << ": " << (report.failures.empty() ? "" : report.failures[0].message);
    // Every domain cell is in a part (these volumes are one connected piece), no other is.
    std::vector<int> size(size_t(parts) + 1, 0);
    for (size_t c = 0; c < domain.size(); ++c) {
      EXPECT_EQ(layout.labels[c] > 0, domain[c] != 0) << "cell " << c;
      ++size[size_t(layout.labels[c])];
    }
    // The reported size ratio is the real one.
    const auto [lo, hi] = std::minmax_element(size.begin() + 1, size.end());
    EXPECT_NEAR(r.value().size_ratio, double(*hi) / double(*lo), 1e-12);
  }
}

// Song 2012's cube results: 4^3 in 8 pieces, and up to 20 pieces on 6^3.
TEST(ExtractParts, Cube4With8PartsRecursive) { expect_extracts({4, 4, 4}, box_domain({4, 4, 4}), 8, 3); }
TEST(ExtractParts, Cube4With8PartsGeneral) { expect_extracts({4, 4, 4}, box_domain({4, 4, 4}), 8, 4); }
TEST(ExtractParts, Cube5With12PartsRecursive) { expect_extracts({5, 5, 5}, box_domain({5, 5, 5}), 12, 3); }
TEST(ExtractParts, Cube6With16PartsRecursive) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 16, 3); }
TEST(ExtractParts, Cube6With20PartsRecursive) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 20, 3, 2); }
TEST(ExtractParts, Cube6With20PartsGeneral) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 20, 4, 2); }

TEST(ExtractParts, LShape) {
  const std::array<int, 3> dims{6, 6, 3};
  std::vector<uint8_t> domain = box_domain(dims);
  for (int z = 0; z < 3; ++z)
    for (int y = 3; y < 6; ++y)
      for (int x = 3; x < 6; ++x) domain[size_t((z * 6 + y) * 6 + x)] = 0;
  expect_extracts(dims, domain, 4, 3);
  expect_extracts(dims, domain, 6, 4);
}

// A square ring (genus 1): 9x9x3 with a 3x3 hole through it.
TEST(ExtractParts, Ring) {
  const std::array<int, 3> dims{9, 9, 3};
  std::vector<uint8_t> domain = box_domain(dims);
  for (int z = 0; z < 3; ++z)
    for (int y = 3; y < 6; ++y)
      for (int x = 3; x < 6; ++x) domain[size_t((z * 9 + y) * 9 + x)] = 0;
  expect_extracts(dims, domain, 6, 3);
  expect_extracts(dims, domain, 6, 4);
}

// No part may span the cube in two directions at once.
/// The cells of attached-later material that part k's sweep (along its direction) holds
/// and that no path through such sweep cells joins to part k or an earlier part.
int64_t stranded_cells(const PartLayout& l, const std::vector<uint8_t>& later) {
  const std::array<int, 3>& d = l.dims;
  auto step = [&](CellIndex c, int dir) -> CellIndex {
    int q[3] = {c % d[0], (c / d[0]) % d[1], c / (d[0] * d[1])};
    q[dir >> 1] += (dir & 1) ? -1 : 1;
    if (q[dir >> 1] < 0 || q[dir >> 1] >= d[size_t(dir >> 1)]) return -1;
    return l.index(q[0], q[1], q[2]);
  };
  int64_t stranded = 0;
  for (int k = 1; k < l.part_count; ++k) {
    const int dir = l.directions[size_t(k - 1)];
    std::vector<uint8_t> sweep(l.labels.size(), 0);
    for (CellIndex c = 0; c < CellIndex(l.labels.size()); ++c)
      if (l.labels[size_t(c)] == k)
        for (CellIndex q = step(c, dir); q >= 0 && l.labels[size_t(q)] != k; q = step(q, dir))
          if (later[size_t(q)]) sweep[size_t(q)] = 1;
    std::vector<CellIndex> queue;
    for (CellIndex c = 0; c < CellIndex(sweep.size()); ++c)
      for (int e = 0; e < 6 && sweep[size_t(c)] == 1; ++e) {
        const CellIndex w = step(c, e);
        if (w >= 0 && l.labels[size_t(w)] > 0 && l.labels[size_t(w)] <= k) {
          sweep[size_t(c)] = 2;
          queue.push_back(c);
        }
      }
    for (size_t h = 0; h < queue.size(); ++h)
      for (int e = 0; e < 6; ++e) {
        const CellIndex w = step(queue[h], e);
        if (w >= 0 && sweep[size_t(w)] == 1) {
          sweep[size_t(w)] = 2;
          queue.push_back(w);
        }
      }
    stranded += std::count(sweep.begin(), sweep.end(), uint8_t(1));
  }
  return stranded;
}

TEST(ExtractParts, NoPieceSweepsOverMaterialItCannotTakeAlong) {
  // A 6 x 3 x 3 bar with a plate of attached-later material beyond a one-voxel gap at each
  // end in x (lugs beyond bolt holes): a piece leaving along x would sweep over a plate
  // that touches no piece, so the attachment could not place it. y and z remain.
  const std::array<int, 3> dims{10, 5, 5};
  std::vector<uint8_t> domain(size_t(10 * 5 * 5), 0), later(domain.size(), 0);
  auto at = [&](int x, int y, int z) { return size_t((z * 5 + y) * 10 + x); };
  for (int z = 1; z <= 3; ++z)
    for (int y = 1; y <= 3; ++y) {
      for (int x = 2; x <= 7; ++x) domain[at(x, y, z)] = 1;
      later[at(0, y, z)] = later[at(9, y, z)] = 1;
    }
  int with_strands = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    ExtractOptions o;
    o.parts = 3;
    o.seed = seed;
    o.time_limit_s = 600;
    auto free = extract_parts(dims, domain, o);
    ASSERT_TRUE(free) << "seed " << seed << ": " << free.error().message;
    with_strands += stranded_cells(free.value().layout, later) > 0;
    o.attached_later = &later;
    auto r = extract_parts(dims, domain, o);
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.error().message;
    const PartLayout& l = r.value().layout;
    EXPECT_EQ(stranded_cells(l, later), 0) << "seed " << seed;
    for (int k = 1; k < l.part_count; ++k) EXPECT_NE(l.directions[size_t(k - 1)] >> 1, 0) << "seed " << seed << " part " << k;
    VerifyOptions v;
    EXPECT_TRUE(verify_interlocking(l, v).ok) << "seed " << seed;
  }
  // Without the material the search does leave along x: the test has something to catch.
  EXPECT_GT(with_strands, 0);
}

TEST(ExtractParts, BuildVolumeIsRespected) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 8, 4, 5, {5, 6, 6}); }

// Balanced: all parts but the last (the base that holds the others) within the tolerance
// band of the mean on a volume where the search has room.
TEST(ExtractParts, PartsAreBalanced) {
  ExtractOptions o;
  o.parts = 6;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    auto r = extract_parts({6, 6, 6}, box_domain({6, 6, 6}), o);
    ASSERT_TRUE(r) << r.error().message;
    std::vector<int> size(7, 0);
    for (PartId l : r.value().layout.labels) ++size[size_t(l)];
    const double mean = 216.0 / 6;
    for (int k = 1; k < 6; ++k) {
      EXPECT_GE(size[size_t(k)], 0.5 * mean) << "seed " << seed << " part " << k;
      EXPECT_LE(size[size_t(k)], 1.5 * mean) << "seed " << seed << " part " << k;
    }
  }
}

TEST(ExtractParts, SameSeedSameLayout) {
  ExtractOptions o;
  o.parts = 6;
  o.seed = 11;
  auto a = extract_parts({5, 5, 5}, box_domain({5, 5, 5}), o), b = extract_parts({5, 5, 5}, box_domain({5, 5, 5}), o);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a.value().layout.labels, b.value().layout.labels);
  EXPECT_EQ(a.value().layout.directions, b.value().layout.directions);
}

// The search's layouts pinned on a build-volume case where pieces often cut the remainder
// (6,602 absorb_cut_off calls over these seeds): a change made for speed must leave every
// decision as it was. The values are those of the search before absorb_cut_off lost its
// grid scan (3cf2d61); absorb_cut_off searching the regions from the last piece cell only
// changes all three, while every other ExtractParts test but one still passes. A deliberate
// change of the search updates them (and says so).
TEST(ExtractParts, TheSearchsLayoutsArePinned) {
  auto fnv = [](const PartLayout& l) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](uint64_t v) { h = (h ^ v) * 1099511628211ull; };
    for (PartId p : l.labels) mix(uint64_t(p));
    for (int8_t d : l.directions) mix(uint64_t(uint8_t(d)));
    return h;
  };
  const uint64_t expected[] = {18301729337814780246ull, 18229455109067567280ull, 11629405225013911354ull};
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    ExtractOptions o;
    o.parts = 6;
    o.seed = seed;
    o.build_volume = {4, 4, 5};
    o.time_limit_s = 600;
    auto r = extract_parts({6, 6, 5}, box_domain({6, 6, 5}), o);
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.error().message;
    EXPECT_EQ(fnv(r.value().layout), expected[seed - 1]) << "seed " << seed;
  }
}

TEST(ExtractParts, TooFewVoxelsIsAnHonestError) {
  ExtractOptions o;
  o.parts = 20;
  auto r = extract_parts({3, 3, 3}, box_domain({3, 3, 3}), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NoSolution);
  EXPECT_NE(r.error().message.find("fewer parts"), std::string::npos);
}

// A search that cannot succeed in its budget ends with NoSolution and a hint, in time.
TEST(ExtractParts, BudgetExhaustedIsAnHonestError) {
  ExtractOptions o;
  o.parts = 16;  // 3x3x4 = 36 voxels in 16 parts: too small to block them all
  o.time_limit_s = 0.5;
  auto r = extract_parts({3, 3, 4}, box_domain({3, 3, 4}), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NoSolution);
  EXPECT_NE(r.error().message.find("--group-size"), std::string::npos);
}

TEST(ExtractParts, AVolumeFarTooSmallForTheCountFailsAtOnce) {
  // 40 parts of at most 2x2x2 voxels cannot hold 512 voxels: the greedy cover needs 64
  // boxes, more than 40 + 1, so no search runs and the message says what to change.
  ExtractOptions o;
  o.parts = 40;
  o.build_volume = {2, 2, 2};
  o.time_limit_s = 5;
  SearchClock clock;
  o.clock = &clock;
  auto r = extract_parts({8, 8, 8}, box_domain({8, 8, 8}), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NoSolution);
  EXPECT_NE(r.error().message.find("need more than 41 boxes"), std::string::npos) << r.error().message;
  EXPECT_LT(clock.seconds(), 0.01);  // 42 windows' scans (0.001 s), not the 5 s budget
  // The check the pipeline makes before it shares a count's time among its margin rounds
  // says the same, and passes where extract_parts searches.
  const Status tight = check_room_for_parts({8, 8, 8}, box_domain({8, 8, 8}), o);
  ASSERT_FALSE(tight);
  EXPECT_EQ(tight.error().message, r.error().message);
  // With room for every voxel (64 parts, 64 boxes) it searches instead.
  o.parts = 64;
  o.time_limit_s = 0.05;
  EXPECT_TRUE(check_room_for_parts({8, 8, 8}, box_domain({8, 8, 8}), o));
  auto s = extract_parts({8, 8, 8}, box_domain({8, 8, 8}), o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message.find("boxes of the build volume"), std::string::npos) << s.error().message;
  o.parts = 300;  // more parts than half the 512 voxels
  const Status few = check_room_for_parts({8, 8, 8}, box_domain({8, 8, 8}), o);
  ASSERT_FALSE(few);
  EXPECT_NE(few.error().message.find("too few for 300 parts"), std::string::npos) << few.error().message;
  o.build_volume = {4, 4, 4};
  o.parts = 8;
  EXPECT_TRUE(check_room_for_parts({8, 8, 8}, box_domain({8, 8, 8}), o));
  o.parts = 6;  // 8 boxes of 4^3 at least: more than 6 + 1
  EXPECT_FALSE(check_room_for_parts({8, 8, 8}, box_domain({8, 8, 8}), o));
}

// A ball of 12 voxels across into boxes of 6: the eight octants fit, but the greedy cover
// (the largest window first) needs more than 9 boxes. The check before the search takes
// the slab cover too, so 8 parts are searched for instead of refused.
TEST(ExtractParts, TheCheckBeforeTheSearchSeesTheOctantsOfABall) {
  const int n = 12;
  const std::vector<uint8_t> ball = test::ball_cells(n, 6);
  const std::vector<MaterialBox> boxes = test::unit_cell_boxes({n, n, n});
  ASSERT_GT(detail::greedy_window_cover({n, n, n}, ball, boxes, {6, 6, 6}, 0, 100), 9);
  ExtractOptions o;
  o.parts = 8;
  o.build_volume = {6, 6, 6};
  EXPECT_TRUE(check_room_for_parts({n, n, n}, ball, o));
  o.parts = 6;  // fewer than the octants: 8 boxes > 6 + 1
  const Status few = check_room_for_parts({n, n, n}, ball, o);
  ASSERT_FALSE(few);
  EXPECT_NE(few.error().message.find("need more than 7 boxes"), std::string::npos) << few.error().message;
}

// The budget is counted work, not the wall clock: a search stopped by it stops at the same
// point, and a search that succeeds makes the same parts, however loaded the machine is.
// Both runs here are made once alone and once with every core spinning; a wall-clock
// budget stops them at a different number of steps.
// The wall clock's safety net is off here (wall_cap_factor 0): it is the one thing that
// may depend on the machine, and a sanitizer build beside another job on the same cores
// once hit it in the loaded half.
TEST(ExtractParts, TheBudgetIsWorkSoALoadedMachineGivesTheSameResult) {
  auto run = [](bool loaded, const std::array<int, 3>& dims, const ExtractOptions& given, SearchClock& clock) {
    std::atomic<bool> stop{false};
    std::vector<std::thread> busy;
    if (loaded)
      for (unsigned t = 0; t < std::max(2u, std::thread::hardware_concurrency()); ++t)
        busy.emplace_back([&] {
          volatile uint64_t x = 0;
          while (!stop.load(std::memory_order_relaxed)) x = x + 1;
        });
    ExtractOptions o = given;
    o.clock = &clock;
    o.wall_cap_factor = 0;
    auto r = extract_parts(dims, box_domain(dims), o);
    stop = true;
    for (std::thread& t : busy) t.join();
    return r;
  };
  // Stopped by the budget: 64 parts of at most 2x2x2 voxels would have to be 64 cubes,
  // which do not interlock (a greedy window cover of the grid takes exactly 64 boxes, so
  // the look-ahead lets the search run).
  ExtractOptions o;
  o.parts = 64;
  o.build_volume = {2, 2, 2};
  o.time_limit_s = 0.05;
  SearchClock alone, loaded;
  auto a = run(false, {8, 8, 8}, o, alone), b = run(true, {8, 8, 8}, o, loaded);
  ASSERT_FALSE(a);
  ASSERT_FALSE(b);
  EXPECT_GE(alone.seconds(), o.time_limit_s);  // it ran to its budget
  EXPECT_EQ(alone.units(), loaded.units());
  EXPECT_EQ(a.error().message, b.error().message);  // it is written to assembly.json
  // Found: the same parts.
  o = ExtractOptions{};
  o.parts = 8;
  o.seed = 3;
  SearchClock alone2, loaded2;
  auto c = run(false, {6, 6, 6}, o, alone2), d = run(true, {6, 6, 6}, o, loaded2);
  ASSERT_TRUE(c && d);
  EXPECT_EQ(c.value().layout.labels, d.value().layout.labels);
  EXPECT_EQ(alone2.units(), loaded2.units());
  EXPECT_GT(alone2.units(), 0);
}

// The budget holds inside a level too: one level's candidates are 40 seeds' growths, and
// on a large grid with large parts (a 3 mm plate at resolution 204: 20,000 cells a part)
// one level once counted 555 search seconds in a round given 1 s. A plate of 160 x 160 x 2
// cells in 4 parts with 0.02 s: the search stops within a few growth steps of its budget.
TEST(ExtractParts, TheBudgetStopsALevelMidway) {
  ExtractOptions o;
  o.parts = 4;
  o.time_limit_s = 0.02;
  o.lanes = 1;
  o.wall_cap_factor = 0;  // the counted budget alone
  SearchClock clock;
  o.clock = &clock;
  const std::array<int, 3> dims{160, 160, 2};
  auto r = extract_parts(dims, box_domain(dims), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NoSolution);
  EXPECT_GE(clock.seconds(), o.time_limit_s);
  EXPECT_LT(clock.seconds(), 2 * o.time_limit_s);
}

// The safety net itself: a search that its counted budget would let run for 1000 search
// seconds stops after about a second of wall time when the net's factor is tiny, and says
// why (the net's floor is one second, so this takes about that).
TEST(ExtractParts, TheWallClockNetStopsASearchFarOverItsBudget) {
  ExtractOptions o;
  o.parts = 64;  // 64 cubes of 2x2x2 voxels do not interlock: the search never succeeds
  o.build_volume = {2, 2, 2};
  o.time_limit_s = 1000;
  o.wall_cap_factor = 1e-9;
  SearchClock clock;
  o.clock = &clock;
  Stopwatch watch;
  auto r = extract_parts({8, 8, 8}, box_domain({8, 8, 8}), o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("stopped by the wall clock"), std::string::npos) << r.error().message;
  EXPECT_LT(watch.seconds(), 60.0);
  EXPECT_LT(clock.seconds(), o.time_limit_s);
}

// Two lanes search side by side; the layout kept is the one found after the least counted
// work (ties to lane 0), exactly as each lane alone would have found it, and the clock is
// charged that lane's work (a failure: the longer lane's). Cubes of 6^3 in 16 parts within
// 4 x 4 x 6 voxels need several restarts on some seeds, so the lanes' work differs.
TEST(ExtractParts, TwoLanesKeepTheLayoutFoundWithLessWork) {
  int both = 0, differ = 0, lane1_kept = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    ExtractOptions o;
    o.parts = 16;
    o.build_volume = {4, 4, 6};
    o.time_limit_s = 0.3;
    o.seed = seed;
    auto run = [&](int lanes, uint64_t s, SearchClock& clock) {
      ExtractOptions x = o;
      x.lanes = lanes;
      x.seed = s;
      x.clock = &clock;
      return extract_parts({6, 6, 6}, box_domain({6, 6, 6}), x);
    };
    SearchClock c0, c1, c2;
    auto a = run(1, seed, c0), b = run(1, lane_seed(seed, 1), c1), two = run(2, seed, c2);
    if (!a && !b) {
      ASSERT_FALSE(two) << "seed " << seed;
      EXPECT_EQ(c2.units(), std::max(c0.units(), c1.units())) << "seed " << seed;
      continue;
    }
    ASSERT_TRUE(two) << "seed " << seed;
    const bool lane0 = a && (!b || c0.units() <= c1.units());
    const auto& kept = lane0 ? a.value() : b.value();
    EXPECT_EQ(two.value().layout.labels, kept.layout.labels) << "seed " << seed;
    EXPECT_EQ(two.value().layout.directions, kept.layout.directions) << "seed " << seed;
    EXPECT_EQ(c2.units(), lane0 ? c0.units() : c1.units()) << "seed " << seed;
    both += a && b;
    lane1_kept += !lane0;
    differ += bool(a) != bool(b) || (a && b && a.value().layout.labels != b.value().layout.labels);
  }
  EXPECT_GT(both, 0);    // the rule was tested where both lanes found a layout
  EXPECT_GT(differ, 0);  // and the lanes' searches are not the same search
  EXPECT_GT(lane1_kept, 0);  // lane 1 won somewhere: "always lane 0" would fail here
}

}  // namespace
}  // namespace interlock
