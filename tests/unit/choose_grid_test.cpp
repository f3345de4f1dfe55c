// The grid chooser: exact longest-axis resolution, slack around the model, seeded, and it
// really keeps the trial with the fewest undesired voxels.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/choose_grid.h"
#include "interlock/load_mesh.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh torus() {
  MeshCheck c = check_mesh(test::make_torus(20, 6, 96, 48), false, "torus", {});
  EXPECT_TRUE(c.mesh);
  return *c.mesh;
}

TEST(ChooseGrid, LongestAxisGetsExactlyTheResolution) {
  const TriMesh m = torus();
  const Box3 box = bounding_box(m.vertices);
  for (int n : {7, 11, 16}) {
    GridOptions o;
    o.resolution = n;
    o.size_trials = 5;
    auto g = choose_grid(m, o);
    ASSERT_TRUE(g);
    const GridSpec& s = g.value().spec;
    EXPECT_EQ(std::max({s.dims[0], s.dims[1]}), n);  // x and y are the long sides (52 mm)
    for (int a = 0; a < 3; ++a) {
      const double lo = box.min[a] - s.origin[a];
      const double hi = s.origin[a] + s.dims[size_t(a)] * s.voxel_size - box.max[a];
      EXPECT_GT(lo, 0.015 * s.voxel_size) << "no grid plane on a bounding-box face";
      EXPECT_GT(hi, 0.015 * s.voxel_size);
    }
  }
}

TEST(ChooseGrid, KeepsTheTrialWithFewestUndesiredVoxels) {
  GridOptions o;
  o.resolution = 9;
  o.size_trials = 12;
  auto g = choose_grid(torus(), o);
  ASSERT_TRUE(g);
  const auto& trials = g.value().trials;
  ASSERT_EQ(trials.size(), 12u);
  const auto best = std::min_element(trials.begin(), trials.end(), [](const GridTrial& a, const GridTrial& b) {
    return a.tiny + a.disconnected < b.tiny + b.disconnected;
  });
  const GridTrial& chosen = trials[size_t(g.value().chosen_trial)];
  EXPECT_EQ(chosen.tiny + chosen.disconnected, best->tiny + best->disconnected);
  EXPECT_EQ(g.value().grid.count_tiny(), chosen.tiny);
}

TEST(ChooseGrid, SameSeedSameGridOtherSeedOtherGrid) {
  const TriMesh m = torus();
  GridOptions o;
  o.seed = 42;
  auto a = choose_grid(m, o), b = choose_grid(m, o);
  o.seed = 43;
  auto c = choose_grid(m, o);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a.value().spec.voxel_size, b.value().spec.voxel_size);
  EXPECT_EQ(a.value().spec.origin, b.value().spec.origin);
  EXPECT_NE(a.value().spec.origin, c.value().spec.origin);
}

TEST(ChooseGrid, FixedVoxelSizeAndTooFineGrids) {
  GridOptions o;
  o.voxel_size_mm = 5;
  auto g = choose_grid(torus(), o);
  ASSERT_TRUE(g);
  EXPECT_EQ(g.value().spec.voxel_size, 5.0);
  EXPECT_EQ(g.value().spec.dims[2], 3);  // 12 mm tall: ceil(12/5 + 0.1)
  o.voxel_size_mm = 0.01;
  auto fine = choose_grid(torus(), o);
  ASSERT_FALSE(fine);
  EXPECT_EQ(fine.error().code, ErrorCode::InvalidArgument);
  EXPECT_NE(fine.error().message.find("over --max-voxels 2000000"), std::string::npos) << fine.error().message;
  // Without the voxel cap the lattice limit still refuses it, before allocating.
  o.max_voxels = int64_t(1) << 40;
  auto lattice = choose_grid(torus(), o);
  ASSERT_FALSE(lattice);
  EXPECT_NE(lattice.error().message.find("grid too fine"), std::string::npos);
}

TEST(ChooseGrid, MaxVoxelsIsExact) {
  GridOptions o;
  o.voxel_size_mm = 5;
  auto g = choose_grid(torus(), o);
  ASSERT_TRUE(g);
  const auto& d = g.value().spec.dims;
  o.max_voxels = int64_t(d[0]) * d[1] * d[2];
  EXPECT_TRUE(choose_grid(torus(), o));
  o.max_voxels -= 1;
  auto over = choose_grid(torus(), o);
  ASSERT_FALSE(over);
  EXPECT_EQ(over.error().message, "grid too large: " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                                      std::to_string(d[2]) + " = " + std::to_string(o.max_voxels + 1) +
                                      " voxels, over --max-voxels " + std::to_string(o.max_voxels) +
                                      "; lower --resolution or raise --max-voxels");
}

}  // namespace
}  // namespace interlock
