// Assembly steps: the disassembly order reversed, insertion against the removal
// direction, and the parts each one rests against, on a constructed layout.
#include <gtest/gtest.h>

#include "interlock/assembly_steps.h"

namespace interlock {
namespace {

TEST(AssemblySteps, ReverseOrderOppositeDirectionsAndNeighbours) {
  // A row of four cells: parts 1 | 2 | 3 | 3; part 1 leaves -x, part 2 leaves +y.
  PartLayout layout;
  layout.dims = {4, 1, 1};
  layout.part_count = 3;
  layout.labels = {1, 2, 3, 3};
  layout.solid = {1, 1, 1, 1};
  layout.directions = {1, 2, -1};
  const auto steps = assembly_steps(layout, {"a.stl", "b.stl", "c.stl"});
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].part, 3);
  EXPECT_EQ(steps[0].direction, -1);
  EXPECT_EQ(steps[0].text, "place c.stl (the base)");
  EXPECT_EQ(steps[1].part, 2);
  EXPECT_EQ(steps[1].direction, 3);  // -y: against its removal +y
  EXPECT_EQ(steps[1].touches, std::vector<int>{3});
  EXPECT_EQ(steps[1].text, "insert b.stl moving -y against c.stl");
  EXPECT_EQ(steps[2].part, 1);
  EXPECT_EQ(steps[2].direction, 0);  // +x
  EXPECT_EQ(steps[2].touches, std::vector<int>{2});  // part 3 is not next to it
  EXPECT_EQ(steps[2].text, "insert a.stl moving +x against b.stl (the key: it locks the whole)");
}

}  // namespace
}  // namespace interlock
