// summary_text_test.cpp — phrases of the text summary that depend on how a run went.
#include <gtest/gtest.h>

#include "cli/print_report.h"

namespace interlock {
namespace {

// Algorithm 1's passes are counted; a set whose voxels all went to the parts the reach
// round sized for them or to the parts whose way out they lie in ran none, and the summary
// says so instead of "in 0 passes".
TEST(SummaryText, AttachedVoxelsSayHowTheyWereAttached) {
  AttachReport a;
  a.attached = 267;
  a.by_owner = 187;
  a.forced = 80;
  EXPECT_EQ(cli::attached_phrase(a), "267 boundary voxels attached before any pass of Algorithm 1 (187 to the parts planned "
                                     "for them, 80 to the parts whose way out they lie in)");
  a.attached = a.by_owner = 1;
  a.forced = 0;
  EXPECT_EQ(cli::attached_phrase(a), "1 boundary voxel attached before any pass of Algorithm 1 (1 to the part planned for it)");
  a.attached = 258;
  a.by_owner = 0;
  a.passes = 1;
  EXPECT_EQ(cli::attached_phrase(a), "258 boundary voxels attached in 1 pass");
  a.by_owner = 200;
  a.passes = 3;
  EXPECT_EQ(cli::attached_phrase(a), "258 boundary voxels attached in 3 passes");
  a = AttachReport{};
  EXPECT_EQ(cli::attached_phrase(a), "no boundary voxels to attach");
}

}  // namespace
}  // namespace interlock
