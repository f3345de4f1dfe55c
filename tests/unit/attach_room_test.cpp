// A boundary voxel no part can take for the build volume: its neighbouring part sheds its
// cells outside its best window (make_room_for_unattached); the result verifies with the
// volume, or nothing changes.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/attach_boundary.h"
#include "interlock/extract_parts.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

// Parts of a 6^3 cube placed at x = 1..6 of a 7 x 6 x 6 grid; the cell v = (0, y, z) is
// a boundary voxel beside the part P at (1, y, z). The volume is the cube: when P spans
// it along x, v fits only once P makes room.
TEST(MakeRoomForUnattached, PlacedVoxelsVerifyWithTheVolumeRefusalsChangeNothing) {
  const std::array<int, 3> cube{6, 6, 6}, dims{7, 6, 6};
  std::vector<MaterialBox> boxes;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 7; ++x) boxes.push_back({Vec3{double(x), double(y), double(z)}, Vec3{x + 1.0, y + 1.0, z + 1.0}});
  auto index = [&](int x, int y, int z) { return CellIndex((z * 6 + y) * 7 + x); };
  int cases = 0, placed = 0;
  for (uint64_t seed = 1; seed <= 24; ++seed) {
    ExtractOptions o;
    o.parts = 5;
    o.seed = seed;
    auto r = extract_parts(cube, std::vector<uint8_t>(216, 1), o);
    ASSERT_TRUE(r) << r.error().message;
    PartLayout layout;
    layout.dims = dims;
    layout.part_count = o.parts;
    layout.directions = r.value().layout.directions;
    layout.labels.assign(7 * 36, 0);
    layout.solid.assign(7 * 36, 0);
    for (int z = 0; z < 6; ++z)
      for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x) {
          layout.labels[size_t(index(x + 1, y, z))] = r.value().layout.labels[size_t((z * 6 + y) * 6 + x)];
          layout.solid[size_t(index(x + 1, y, z))] = 1;
        }
    const CellIndex v = index(0, 3, 3);
    const PartId p = layout.labels[size_t(index(1, 3, 3))];
    std::vector<MaterialBox> part(size_t(o.parts) + 1);
    for (size_t c = 0; c < layout.labels.size(); ++c) part[layout.labels[c]].add(boxes[c]);
    MaterialBox with_v = part[size_t(p)];
    with_v.add(boxes[size_t(v)]);
    // The volume is the cube: every part fits it, P with v only when P does not span the
    // cube along x.
    const std::array<double, 3> limit{6.5, 6.5, 6.5};
    if (fits_build_volume(with_v, limit, 0)) continue;  // v fits as it is: not this test's case
    ++cases;
    const PartLayout before = layout;
    std::vector<CellIndex> left{v};
    const int64_t n = make_room_for_unattached(layout, left, boxes, limit, 3, 216);
    if (n == 1) {
      ++placed;
      EXPECT_TRUE(left.empty());
      EXPECT_NE(layout.labels[size_t(v)], 0);
      VerifyOptions check;
      check.build_volume_mm = limit;
      check.material = &boxes;
      const VerifyReport report = verify_interlocking(layout, check);
      EXPECT_TRUE(report.ok) << "seed " << seed << ": " << (report.failures.empty() ? "" : report.failures[0].message);
      for (size_t c = 0; c < layout.labels.size(); ++c) {
        if (layout.solid[c]) {
          EXPECT_NE(layout.labels[c], 0);  // nothing dropped
        }
      }
      EXPECT_TRUE(fits_build_volume([&] {
        MaterialBox b;
        for (size_t c = 0; c < layout.labels.size(); ++c)
          if (layout.labels[c] == p) b.add(boxes[c]);
        return b;
      }(), limit)) << "seed " << seed;
    } else {
      EXPECT_EQ(n, 0);
      EXPECT_EQ(left, std::vector<CellIndex>{v});
      EXPECT_EQ(layout.labels, before.labels) << "seed " << seed;
    }
    // A refusal from the caller's own check changes nothing either.
    PartLayout again = before;
    std::vector<CellIndex> left2{v};
    EXPECT_EQ(make_room_for_unattached(again, left2, boxes, limit, 3, 216, [](const PartLayout&) { return false; }), 0);
    EXPECT_EQ(again.labels, before.labels);
  }
  ASSERT_GT(cases, 0);
  EXPECT_GT(placed, 0) << "of " << cases;
}

}  // namespace
}  // namespace interlock
