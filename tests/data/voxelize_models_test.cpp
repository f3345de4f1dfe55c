// The paper's Table 1 models at its grid resolutions: after deformation no tiny and no
// disconnected voxel is left, the model moved little, and it is still a valid solid.
#include <gtest/gtest.h>

#include <algorithm>

#include "cgal/surface_ops.h"
#include "interlock/choose_grid.h"
#include "interlock/deform_fragments.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

struct TableModel {
  const char* file;
  int resolution;  // voxels along the longest axis, as in the paper's Table 1
};

void PrintTo(const TableModel& m, std::ostream* os) { *os << m.file; }

class TableModels : public ::testing::TestWithParam<TableModel> {};

TEST_P(TableModels, DeformationLeavesNoTinyOrDisconnectedVoxel) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions o;
  o.input = dir + "/models/" + GetParam().file;
  o.grid.resolution = GetParam().resolution;
  o.stop_before_extraction = true;
  auto r = run_pipeline(o);
  ASSERT_TRUE(r) << r.error().message;
  const PipelineResult& p = r.value();
  const auto& d = p.grid.dims;
  EXPECT_EQ(*std::max_element(d.begin(), d.end()), GetParam().resolution);
  EXPECT_GT(p.before_deformation.tiny + p.before_deformation.disconnected, 0) << "nothing was tested";
  EXPECT_EQ(p.after_deformation.tiny, 0);
  EXPECT_EQ(p.after_deformation.disconnected, 0);
  EXPECT_LT(p.deformation.max_displacement_voxels, 0.5);
  // The reported displacement is the farthest of every vertex, though the deformation
  // measures only the moved ones and those off the first remeshing's projections.
  EXPECT_EQ(p.deformation.max_displacement_mm, cgal::max_distance_to_surface(p.input_mesh, p.model.vertices));
  EXPECT_GT(p.after_deformation.full, 0);
  EXPECT_GT(p.after_deformation.internal, p.after_deformation.full);
  EXPECT_EQ(p.after_deformation.internal + p.after_deformation.boundary, p.after_deformation.total);
  EXPECT_NEAR(signed_volume(p.model), p.input.volume_mm3, 0.02 * p.input.volume_mm3);
  EXPECT_FALSE(cgal::does_self_intersect(p.model));
  // The voxel fractions add up to the model's volume (sampling error only).
  EXPECT_NEAR(p.voxels.volume_mm3(), signed_volume(p.model), 0.03 * p.input.volume_mm3);
}

const TableModel kTable[] = {{"duck.obj", 11},  {"bimba.obj", 11},  {"max_planck.obj", 11},
                             {"bunny.obj", 12}, {"rabbit.off", 16}, {"buddha_head.obj", 16}};

// Table 1's low-poly rabbit (902 faces) at 200 mm, grid of 16, seed 3: CGAL's isotropic
// remeshing folds its surface at a crease. Remeshing the cells of the crossing faces again
// mends it, and the deformation goes on on the isotropic mesh.
PipelineOptions rabbit_seed_3(const std::string& dir) {
  PipelineOptions o;
  o.input = dir + "/models/rabbit.off";
  o.load.scale = test::scale_to_longest(o.input, 200);
  o.grid.resolution = 16;
  o.grid.seed = 3;
  o.stop_before_extraction = true;
  return o;
}

void expect_a_sound_deformation(const PipelineResult& p) {
  for (const std::string& w : p.warnings) EXPECT_EQ(w.find("another placement"), std::string::npos) << w;
  EXPECT_GT(p.deformation.fragments_moved, 0);
  EXPECT_EQ(p.after_deformation.tiny, 0);
  EXPECT_EQ(p.after_deformation.disconnected, 0);
  EXPECT_FALSE(cgal::does_self_intersect(p.model));
  EXPECT_NEAR(signed_volume(p.model), p.input.volume_mm3, 0.02 * p.input.volume_mm3);
}

/// The error of `o`'s deformation, run by itself on the grid the pipeline chose (no
/// fallback); a success is a test failure (the case no longer folds: another CGAL?).
Error deformation_failure(const PipelineResult& p, const PipelineOptions& o) {
  auto grid = choose_grid(p.input_mesh, o.grid);
  if (!grid) return grid.error();
  auto d = deform_fragments(p.input_mesh, grid.value().grid, o.deform, o.grid.sample);
  if (d) {
    ADD_FAILURE() << "the deformation no longer fails on this grid (another CGAL?): choose another seed";
    return Error{ErrorCode::Internal, "succeeded"};
  }
  return d.error();
}

TEST(TableRabbit, AFoldOfTheRemeshIsRemeshedAgain) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  auto r = run_pipeline(rabbit_seed_3(dir));
  ASSERT_TRUE(r) << r.error().message;
  const PipelineResult& p = r.value();
  EXPECT_EQ(p.deformation.remesh, RemeshMethod::Isotropic);
  EXPECT_GE(p.deformation.folds_remeshed, 1)
      << "isotropic remeshing no longer folds this case (another CGAL?): choose another seed";
  expect_a_sound_deformation(p);
}

// Without the mending the fold fails the isotropic deformation; the same grid is deformed
// again on split edges, and that one is kept: no other placement.
TEST(TableRabbit, AnUnmendedFoldKeepsTheGridTheSeedChose) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions o = rabbit_seed_3(dir);
  o.deform.remesh_mendings = 0;
  auto r = run_pipeline(o);
  ASSERT_TRUE(r) << r.error().message;
  const PipelineResult& p = r.value();
  ASSERT_EQ(p.deformation.remesh, RemeshMethod::Split);
  EXPECT_EQ(p.deformation.folds_remeshed, 0);
  expect_a_sound_deformation(p);
  // The isotropic remesh on that grid does fail: the case is what it says.
  EXPECT_EQ(deformation_failure(p, o).code, ErrorCode::GeometryFailure);
}

// Table 1's Max Planck at 200 mm, grid of 11, seed 21: the isotropic remesh, which
// coarsens this surface (so it is not checked right away by default), folds two faces
// just outside the cells around the voxels to fix, where the remesher moved the patch's
// border. The final check must see them (it once covered the cells around those voxels
// only, and the fold reached the CSG); the pipeline then deforms again with every
// remeshing checked, which mends the fold.
TEST(TableMaxPlanck, AFoldPastTheCellsAroundTheFixesIsFoundAndMended) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions o;
  o.input = dir + "/models/max_planck.obj";
  o.load.scale = test::scale_to_longest(o.input, 200);
  o.grid.resolution = 11;
  o.grid.seed = 21;
  o.stop_before_extraction = true;
  auto r = run_pipeline(o);
  ASSERT_TRUE(r) << r.error().message;
  const PipelineResult& p = r.value();
  EXPECT_EQ(p.deformation.remesh, RemeshMethod::Isotropic);
  EXPECT_GE(p.deformation.folds_remeshed, 1);
  expect_a_sound_deformation(p);
  // The default deformation on that grid is what folds: the case is what it says.
  const Error e = deformation_failure(p, o);
  EXPECT_EQ(e.code, ErrorCode::GeometryFailure);
  EXPECT_EQ(e.message, kDeformationFolded);
}

INSTANTIATE_TEST_SUITE_P(Table1, TableModels, ::testing::ValuesIn(kTable), [](const auto& param_info) {
  std::string n = param_info.param.file;
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
});

}  // namespace
}  // namespace interlock
