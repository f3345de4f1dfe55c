// Extraction on the internal volume of every shared model: the paper's Table 1 models at
// its grids and part counts, the others at settings that give each a real internal volume;
// 20 seeds, group sizes 3 and 4, every layout checked by the verifier here again.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/extract_parts.h"
#include "interlock/pipeline.h"
#include "interlock/verify_interlocking.h"
#include "model_cases.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::ModelCase;

class ExtractModels : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ExtractModels, TwentySeedsVerifiedAtGroupSizes3And4) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions p;
  p.input = dir + "/models/" + GetParam().file;
  p.grid.resolution = GetParam().resolution;
  p.stop_before_extraction = true;
  auto run = run_pipeline(p);
  ASSERT_TRUE(run) << run.error().message;
  const auto& roles = run.value().classes.roles;
  std::vector<uint8_t> internal(roles.size());
  for (size_t c = 0; c < roles.size(); ++c) internal[c] = roles[c] == CellRole::Internal;
  for (int group = 3; group <= 4; ++group)
    for (uint64_t seed = 1; seed <= uint64_t(test::seeds_for_run(20)); ++seed) {
      ExtractOptions o;
      o.parts = GetParam().parts;
      o.group_size = group;
      o.seed = seed;
      auto r = extract_parts(run.value().grid.dims, internal, o);
      ASSERT_TRUE(r) << "K=" << group << " seed " << seed << ": " << r.error().message;
      VerifyOptions v;
      v.group_size = group;
      const VerifyReport report = verify_interlocking(r.value().layout, v);
      ASSERT_TRUE(report.ok) << "K=" << group << " seed " << seed << ": " << report.failures[0].message;
      EXPECT_EQ(r.value().layout.part_count, GetParam().parts);
      // Only internal cells are used, and all of the largest connected internal volume.
      int64_t used = 0;
      for (size_t c = 0; c < internal.size(); ++c) {
        const PartId l = r.value().layout.labels[c];
        if (l > 0) ++used;
        ASSERT_TRUE(l == 0 || internal[c]);
      }
      EXPECT_EQ(used + r.value().excluded_cells, std::count(internal.begin(), internal.end(), uint8_t(1)));
    }
}


INSTANTIATE_TEST_SUITE_P(AllModels, ExtractModels, ::testing::ValuesIn(test::kModelCases),
                         [](const auto& param_info) { return test::model_case_name(param_info.param); });

}  // namespace
}  // namespace interlock
