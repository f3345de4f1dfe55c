// The exact verifier: the DBG criterion against a brute-force subset oracle on thousands
// of random assemblies, the sweep against naive ray marching, and hand-made cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>

#include "interlock/random.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

/// n connected parts grown from random seeds over the kept cells (others empty).
PartLayout random_layout(Rng& rng, int nx, int ny, int nz, int n, double keep) {
  PartLayout layout;
  layout.dims = {nx, ny, nz};
  layout.part_count = n;
  const size_t cells = size_t(nx) * ny * nz;
  layout.labels.assign(cells, 0);
  layout.solid.assign(cells, 1);
  layout.directions.assign(size_t(n), -1);
  std::vector<uint8_t> kept(cells);
  for (auto& k : kept) k = rng.uniform() < keep;
  std::vector<int> frontier;
  for (int p = 1; p <= n; ++p)
    for (int t = 0; t < 200; ++t) {
      const size_t c = rng.below(cells);
      if (kept[c] && !layout.labels[c]) {
        layout.labels[c] = PartId(p);
        frontier.push_back(int(c));
        break;
      }
    }
  while (!frontier.empty()) {
    const size_t i = rng.below(frontier.size());
    const int c = frontier[i], x = c % nx, y = (c / nx) % ny, z = c / (nx * ny);
    const int nb[6][3] = {{x + 1, y, z}, {x - 1, y, z}, {x, y + 1, z}, {x, y - 1, z}, {x, y, z + 1}, {x, y, z - 1}};
    std::vector<int> open;
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= nx || q[1] >= ny || q[2] >= nz) continue;
      const int nc = layout.index(q[0], q[1], q[2]);
      if (kept[size_t(nc)] && !layout.labels[size_t(nc)]) open.push_back(nc);
    }
    if (open.empty()) {
      frontier.erase(frontier.begin() + long(i));
      continue;
    }
    const int nc = open[rng.below(open.size())];
    layout.labels[size_t(nc)] = layout.labels[size_t(c)];
    frontier.push_back(nc);
  }
  return layout;
}

/// Brute force: the key moves, and no subset other than {key} and its complement does.
bool oracle_interlocking(const BlockingGraphs& g, const std::vector<int>& members, int key) {
  const int m = int(members.size());
  bool key_moves = false;
  for (uint32_t mask = 1; mask + 1 < (1u << m); ++mask) {
    for (int dir = 0; dir < 6; ++dir) {
      const auto& adj = g.adjacency[size_t(dir >> 1)];
      bool free = true;
      for (int i = 0; i < m && free; ++i) {
        if (!(mask >> i & 1)) continue;
        for (int j = 0; j < m && free; ++j) {
          if (mask >> j & 1) continue;
          const int a = members[size_t(i)] - 1, b = members[size_t(j)] - 1;
          // Moving the set along +axis hits b if a -> b; along -axis if b -> a.
          if ((dir & 1) == 0 ? adj[size_t(a)][size_t(b)] : adj[size_t(b)][size_t(a)]) free = false;
        }
      }
      if (!free) continue;
      const bool only_key = std::popcount(mask) == 1 && members[size_t(std::countr_zero(mask))] == key;
      const bool all_but_key = std::popcount(mask) == m - 1 && !(mask >> (std::find(members.begin(), members.end(), key) - members.begin()) & 1);
      if (only_key || all_but_key) key_moves = true;
      else return false;
    }
  }
  return key_moves;
}

TEST(VerifyInterlocking, DbgCriterionEqualsBruteForceOracle) {
  Rng rng(2026);
  int samples = 0, interlocking = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    const int side = 4 + int(rng.below(3));  // 4^3 .. 6^3
    const int n = 3 + int(rng.below(6));     // 3 .. 8 parts
    PartLayout layout = random_layout(rng, side, side, side, n, 0.6 + 0.4 * rng.uniform());
    const BlockingGraphs g = blocking_graphs(layout);
    std::vector<int> members;
    for (int p = 1; p <= n; ++p)
      if (std::count(layout.labels.begin(), layout.labels.end(), p) > 0) members.push_back(p);
    if (members.size() < 2) continue;
    for (int key : members) {
      std::vector<int> moving;
      int dir = -1;
      const bool fast = is_interlocking(g, members, key, &moving, &dir);
      ASSERT_EQ(fast, oracle_interlocking(g, members, key)) << "sample " << iter << " key " << key;
      ++samples;
      interlocking += fast;
      if (!fast && !moving.empty()) {
        // The witness really moves: no blocking edge leaves it along `dir`.
        const auto& adj = g.adjacency[size_t(dir >> 1)];
        for (int a : moving)
          for (int b : members) {
            if (std::find(moving.begin(), moving.end(), b) != moving.end()) continue;
            EXPECT_FALSE((dir & 1) == 0 ? adj[size_t(a - 1)][size_t(b - 1)] : adj[size_t(b - 1)][size_t(a - 1)]);
          }
      }
    }
  }
  EXPECT_GT(samples, 10000);
  EXPECT_GT(interlocking, 100) << "the sample must contain interlocking assemblies";
}

TEST(VerifyInterlocking, SweepEqualsNaiveRayMarching) {
  Rng rng(7);
  for (int iter = 0; iter < 300; ++iter) {
    const int n = 3 + int(rng.below(6));
    PartLayout layout = random_layout(rng, 5, 4, 6, n, 0.8);
    const VerifyReport r = verify_interlocking(layout, {});
    ASSERT_EQ(r.removable_directions.size(), size_t(n));
    const auto& d = layout.dims;
    for (int k = 1; k <= n; ++k)
      for (int dir = 0; dir < 6; ++dir) {
        bool blocked = false;
        for (int z = 0; z < d[2]; ++z)
          for (int y = 0; y < d[1]; ++y)
            for (int x = 0; x < d[0]; ++x) {
              if (layout.labels[size_t(layout.index(x, y, z))] != k) continue;
              int q[3] = {x, y, z};
              for (;;) {
                q[dir >> 1] += (dir & 1) ? -1 : 1;
                if (q[dir >> 1] < 0 || q[dir >> 1] >= d[size_t(dir >> 1)]) break;
                if (layout.labels[size_t(layout.index(q[0], q[1], q[2]))] > k) blocked = true;
              }
            }
        EXPECT_EQ(bool(r.removable_directions[size_t(k - 1)] >> dir & 1), !blocked) << iter << " part " << k << " dir " << dir;
      }
  }
}

PartLayout fixture(std::array<int, 3> dims, const std::vector<int8_t>& dirs, const char* labels) {
  PartLayout layout;
  layout.dims = dims;
  layout.part_count = int(dirs.size());
  layout.directions = dirs;
  for (const char* c = labels; *c; ++c) layout.labels.push_back(PartId(*c - '0'));
  layout.solid.assign(layout.labels.size(), 1);
  return layout;
}

TEST(VerifyInterlocking, TwoParts) {
  // x=0 is part 1, x=1 part 2: part 1 leaves along -x, +-y or +-z, never +x.
  PartLayout two = fixture({2, 1, 1}, {kNegX, -1}, "12");
  EXPECT_TRUE(verify_interlocking(two, {}).ok);
  two.directions[0] = kPosX;
  const VerifyReport r = verify_interlocking(two, {});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failures[0].check, "disassembly");
  EXPECT_EQ(r.failures[0].parts, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.failures[0].direction, kPosX);
}

// Found by random search (3x3x2, 3 parts), verified by the oracle test's criterion: the key
// leaves along -x, part 2 along +z; along one axis the whole graph is one cycle through the
// key although the two other parts alone are not strongly connected (ALGORITHM.md §1.3's
// caution: "G - k strongly connected" is sufficient, not necessary).
const char* kHook = "222233112112132132";

TEST(VerifyInterlocking, RecursiveHookAndTheMutualCycle) {
  const PartLayout hook = fixture({3, 3, 2}, {kNegX, kPosZ, -1}, kHook);
  const VerifyReport r = verify_interlocking(hook, {});
  EXPECT_TRUE(r.ok) << (r.failures.empty() ? "" : r.failures[0].message);
  const BlockingGraphs g = blocking_graphs(hook);
  bool mutual_cycle_axis = false;
  for (const auto& a : g.adjacency) {
    const bool rest_sc = a[1][2] && a[2][1];
    const bool whole_sc = (a[0][1] || (a[0][2] && a[2][1])) && (a[1][0] || (a[1][2] && a[2][0])) &&
                          (a[2][0] || (a[2][1] && a[1][0])) && (a[0][2] || (a[0][1] && a[1][2])) &&
                          (a[1][2] || (a[1][0] && a[0][2])) && (a[2][1] || (a[2][0] && a[0][1]));
    mutual_cycle_axis = mutual_cycle_axis || (whole_sc && !rest_sc);
  }
  EXPECT_TRUE(mutual_cycle_axis);
  // Any other part as key fails, with a witness.
  std::vector<int> moving;
  int dir = -1;
  EXPECT_FALSE(is_interlocking(g, {1, 2, 3}, 2, &moving, &dir));
  EXPECT_FALSE(is_interlocking(g, {1, 2, 3}, 3, &moving, &dir));
}

TEST(VerifyInterlocking, CoMovingPairFailsAtGroupSize3AndPassesAt4) {
  // Found by random search (4x3x3, 4 parts): the whole interlocks with key 1 and comes apart
  // in order, but once part 1 is out, the rest {2, 3, 4} no longer interlocks with key 2.
  const PartLayout p = fixture({4, 3, 3}, {kNegX, kNegZ, kNegX, -1}, "222213441333234223441133333423441111");
  VerifyOptions k3, k4;
  k3.group_size = 3;
  k4.group_size = 4;
  const VerifyReport r3 = verify_interlocking(p, k3), r4 = verify_interlocking(p, k4);
  EXPECT_TRUE(r4.ok) << (r4.failures.empty() ? "" : r4.failures[0].message);
  ASSERT_FALSE(r3.ok);
  EXPECT_EQ(r3.failures[0].check, "recursive");
  EXPECT_FALSE(r3.failures[0].parts.empty()) << "a witness subset";
}

TEST(VerifyInterlocking, DisconnectedPartsBuildVolumeAndBadLabels) {
  PartLayout p = fixture({3, 3, 2}, {kNegX, kPosZ, -1}, kHook);
  VerifyOptions small;
  small.build_volume = {2, 2, 2};
  VerifyReport r = verify_interlocking(p, small);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failures[0].check, "build_volume");
  PartLayout split = p;
  split.labels[0] = 3;  // a lone cell of part 3 in the corner
  r = verify_interlocking(split, {});
  // Cell 0 leaves part 2 too: its neighbour (0,1,0) was joined to part 2 only through it.
  // Each split part is reported once, with its piece count.
  std::vector<int> split_parts;
  for (const VerifyFailure& f : r.failures)
    if (f.check == "connected") {
      split_parts.insert(split_parts.end(), f.parts.begin(), f.parts.end());
      EXPECT_NE(f.message.find("2 pieces"), std::string::npos) << f.message;
    }
  EXPECT_EQ(split_parts, (std::vector<int>{2, 3}));
  PartLayout bad = p;
  bad.labels[5] = 9;
  r = verify_interlocking(bad, {});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failures[0].check, "labels");
}

TEST(VerifyInterlocking, BlockingCountsOnlySolidContacts) {
  // The hook's blocking rests on contacts; turning every cell to boundary removes all
  // blocking, so nothing interlocks any more (removal sweeps still see every cell).
  PartLayout p = fixture({3, 3, 2}, {kNegX, kPosZ, -1}, kHook);
  std::fill(p.solid.begin(), p.solid.end(), 0);
  const VerifyReport r = verify_interlocking(p, {});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failures[0].check, "interlocking");
}

}  // namespace
}  // namespace interlock
