// Seam refinement on a constructed two-part assembly: a salient seam moves when the
// verifier allows it, stays when every move would break the assembly; the score never rises.
#include <gtest/gtest.h>

#include "interlock/refine_seams.h"

namespace interlock {
namespace {

// A 3x3 cup (part 2) around a 1-voxel key (part 1, leaving +z) at its top centre, all
// solid; above it `layers` boundary layers, the column over the key in part 1, the rest
// part 2.
struct Cup {
  PartLayout layout;
  VoxelGrid grid;
  SaliencyGraph saliency;

  explicit Cup(int layers) {
    const std::array<int, 3> dims{3, 3, 2 + layers};
    layout.dims = dims;
    layout.part_count = 2;
    layout.directions = {4, -1};  // +z
    grid.spec.dims = dims;
    const size_t n = size_t(dims[0]) * dims[1] * dims[2];
    layout.labels.assign(n, 2);
    layout.solid.assign(n, 0);
    grid.cells.resize(n);
    for (auto& c : grid.cells) {
      c.type = VoxelType::Full;
      c.volume = 1;
      c.contact.fill(1);
    }
    for (int z = 0; z < 2; ++z)
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) layout.solid[size_t(layout.index(x, y, z))] = 1;
    for (int z = 1; z < dims[2]; ++z) layout.labels[size_t(layout.index(1, 1, z))] = 1;
    saliency.voxel_saliency.assign(n, 0);
  }
  CellIndex at(int x, int y, int z) const { return layout.index(x, y, z); }
  void edge(CellIndex a, CellIndex b, float s) { saliency.edges.push_back({std::min(a, b), std::max(a, b), s}); }
};

TEST(RefineSeams, ASalientSeamMovesWhenTheAssemblyAllowsIt) {
  Cup cup(1);
  cup.edge(cup.at(1, 1, 2), cup.at(2, 1, 2), 0.9f);
  ASSERT_TRUE(verify_interlocking(cup.layout, {}).ok);
  const SeamReport r = refine_seams(cup.layout, cup.grid, cup.saliency, {}, {});
  EXPECT_DOUBLE_EQ(r.score_before, 0.9f);
  EXPECT_DOUBLE_EQ(r.score_after, 0);
  EXPECT_EQ(r.moves, 1);
  // The part-2 voxel joined the key (the key's own voxel could not leave it: it is in the
  // key's way out).
  EXPECT_EQ(cup.layout.labels[size_t(cup.at(2, 1, 2))], 1);
  EXPECT_TRUE(verify_interlocking(cup.layout, {}).ok);
}

TEST(RefineSeams, AMoveThatBreaksTheAssemblyIsNotMade) {
  Cup cup(2);
  // (2,1,2) has part 2's (2,1,3) above it: in the key it would stop the key; and the key's
  // (1,1,2) given to part 2 would stop it too.
  cup.edge(cup.at(1, 1, 2), cup.at(2, 1, 2), 0.9f);
  ASSERT_TRUE(verify_interlocking(cup.layout, {}).ok);
  const std::vector<PartId> before = cup.layout.labels;
  const SeamReport r = refine_seams(cup.layout, cup.grid, cup.saliency, {}, {});
  EXPECT_EQ(r.moves, 0);
  EXPECT_GT(r.trials, 0);
  EXPECT_DOUBLE_EQ(r.score_after, r.score_before);
  EXPECT_EQ(cup.layout.labels, before);
}

TEST(RefineSeams, DisabledLeavesTheLayout) {
  Cup cup(1);
  cup.edge(cup.at(1, 1, 2), cup.at(2, 1, 2), 0.9f);
  SeamOptions off;
  off.enabled = false;
  const SeamReport r = refine_seams(cup.layout, cup.grid, cup.saliency, {}, off);
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(cup.layout.labels[size_t(cup.at(2, 1, 2))], 2);
}

TEST(RefineSeams, AWeakFaceIsNoPlaceToMoveTo) {
  Cup cup(1);
  cup.edge(cup.at(1, 1, 2), cup.at(2, 1, 2), 0.9f);
  cup.grid.cells[size_t(cup.at(2, 1, 2))].contact[1] = 0.02f;  // the face towards the key
  const SeamReport r = refine_seams(cup.layout, cup.grid, cup.saliency, {}, {});
  EXPECT_EQ(r.moves, 0);
}

}  // namespace
}  // namespace interlock
