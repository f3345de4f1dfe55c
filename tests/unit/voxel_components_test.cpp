// label_components (detail/voxel_components.h): the row-wise labelling gives exactly the
// labels of the point-by-point breadth-first search, on random blocks of every size and on
// shapes that need many sweeps, and counts constructed pieces exactly.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "detail/voxel_components.h"
#include "interlock/random.h"

namespace interlock {
namespace {

int count_of(const std::vector<uint8_t>& solid, int n) {
  std::vector<int32_t> label;
  return detail::label_components(solid, n, label);
}

TEST(LabelComponents, SameLabelsAsThePointSearchOnRandomBlocks) {
  Rng rng(7);
  int blocks = 0, multi = 0;
  for (int n = 1; n <= 17; ++n)
    for (int trial = 0; trial < 60; ++trial) {
      const double density = 0.1 + 0.8 * double(trial % 9) / 8.0;
      std::vector<uint8_t> solid(size_t(n) * n * n);
      for (auto& s : solid) s = rng.uniform(0.0, 1.0) < density;
      std::vector<int32_t> fast, ref;
      const int a = detail::label_components(solid, n, fast);
      const int b = detail::label_components_by_points(solid, n, ref);
      ASSERT_EQ(a, b) << "n " << n << " trial " << trial;
      ASSERT_EQ(fast, ref) << "n " << n << " trial " << trial;
      ++blocks;
      multi += a > 1;
    }
  EXPECT_EQ(blocks, 17 * 60);
  EXPECT_GT(multi, 300);  // the cases exercise several pieces per block, not only one
}

TEST(LabelComponents, ASerpentineNeedsManySweepsAndStaysOnePiece) {
  // Lanes along z at every other y, each joined to the next at alternate ends: one
  // 6-connected path that turns back at every lane, so the row-wise flood must sweep
  // down as well as up (the empty rows between the lanes keep the lanes apart otherwise).
  const int n = 17;
  std::vector<uint8_t> solid(size_t(n) * n * n, 0);
  auto at = [&](int x, int y, int z) -> uint8_t& { return solid[size_t((z * n + y) * n + x)]; };
  for (int y = 0; y < n; y += 2) {
    for (int z = 0; z < n; ++z) at(0, y, z) = 1;             // a lane along z
    if (y + 2 < n) at(0, y + 1, (y / 2) % 2 == 0 ? n - 1 : 0) = 1;  // its turn to the next lane
  }
  std::vector<int32_t> fast, ref;
  EXPECT_EQ(detail::label_components(solid, n, fast), 1);
  EXPECT_EQ(detail::label_components_by_points(solid, n, ref), 1);
  EXPECT_EQ(fast, ref);
  // Cutting one turn leaves two pieces, the second labelled after the first.
  at(0, 7, (7 / 2) % 2 == 0 ? n - 1 : 0) = 0;
  EXPECT_EQ(detail::label_components(solid, n, fast), 2);
  EXPECT_EQ(fast[size_t((0 * n + 0) * n + 0)], 0);
  EXPECT_EQ(fast[size_t(((n - 1) * n + 16) * n + 0)], 1);
}

TEST(LabelComponents, ExactCountsOnConstructedBlocks) {
  const int n = 9;
  std::vector<uint8_t> solid(size_t(n) * n * n, 0);
  EXPECT_EQ(count_of(solid, n), 0);
  std::fill(solid.begin(), solid.end(), uint8_t(1));
  EXPECT_EQ(count_of(solid, n), 1);
  // Points only diagonal to each other are apart (6-connectivity): a 3D checkerboard
  // holds one piece per solid point.
  int solid_points = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const bool s = (x + y + z) % 2 == 0;
        solid[size_t((z * n + y) * n + x)] = s;
        solid_points += s;
      }
  EXPECT_EQ(count_of(solid, n), solid_points);
  // Two slabs separated by an empty plane.
  for (size_t p = 0; p < solid.size(); ++p) solid[p] = (p / size_t(n * n)) != 4;
  EXPECT_EQ(count_of(solid, n), 2);
}

}  // namespace
}  // namespace interlock
