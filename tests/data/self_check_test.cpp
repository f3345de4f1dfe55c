// The load's self-intersection test beside the deformation (PipelineOptions::
// self_check_beside) against the same test in the load: the same folders byte for byte on
// a clean model and on one the load repairs, and the same error on one it cannot repair.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

std::vector<std::string> files_in(const std::string& root) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file()) found.push_back(std::filesystem::relative(e.path(), root).string());
  std::sort(found.begin(), found.end());
  return found;
}

// duck.obj has no self-intersection; pumpkin.obj has 3 face pairs the load repairs. With
// the test beside the deformation the pumpkin is found out after it and run again from the
// load: had the run gone on with the unrepaired mesh, its report would say "ok" and its
// parts would be cut from another surface.
TEST(SelfCheckBeside, GivesTheFoldersOfTheTestInTheLoad) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  for (const char* model : {"duck.obj", "pumpkin.obj"}) {
    SCOPED_TRACE(model);
    test::TempDir tmp;
    PipelineOptions p;
    p.input = dir + "/models/" + model;
    p.load.scale = test::scale_to_longest(p.input, 200);
    p.grid.resolution = 11;
    p.extraction.parts = 6;
    p.build_volume_mm = {190, 190, 190};
    std::vector<PipelineResult> runs;
    for (const bool beside : {true, false}) {
      p.self_check_beside = beside;
      p.output_dir = tmp.file(beside ? "beside" : "in_load");
      auto run = run_pipeline(p);
      ASSERT_TRUE(run) << run.error().message;
      runs.push_back(std::move(run).value());
    }
    const bool repaired = std::string(model) == "pumpkin.obj";
    for (const PipelineResult& r : runs) {
      EXPECT_EQ(r.input.verdict, repaired ? "ok (repaired)" : "ok");
      if (repaired)
        EXPECT_GT(r.input.defects.self_intersecting_pairs, 0);
      else
        EXPECT_EQ(r.input.defects.self_intersecting_pairs, 0);  // checked, not left at -1
    }
    const std::vector<std::string> names = files_in(tmp.file("beside"));
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(files_in(tmp.file("in_load")), names);
    for (const std::string& n : names)
      EXPECT_TRUE(test::read_file(tmp.file("beside/" + n)) == test::read_file(tmp.file("in_load/" + n))) << n << " differs";
  }
}

// A bar poking out through a cube's face, a self-intersection too large to repair (10
// faces; at most 8): every other check of the load passes, so the run with the test beside
// goes on to the deformation (at --scale 1e-9 it stops at the model's size, which the load
// with the test would never reach) and must end in the error of the test in the load.
TEST(SelfCheckBeside, AnUnrepairableInputGivesTheErrorOfTheTestInTheLoad) {
  test::TempDir tmp;
  const std::string path = tmp.file("poke.obj");
  test::write_obj(path, test::append(test::make_box({0, 0, 0}, {10, 10, 10}), test::make_box({8, 3, 3}, {12, 6, 6})));
  LoadOptions deferred;
  deferred.defer_self_intersections = true;
  auto loaded = load_mesh(path, deferred);  // what the run with the test beside goes on with
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded.value().report.defects.self_intersecting_pairs, -1);
  auto pairs = self_intersecting_pairs(loaded.value().mesh, true);
  ASSERT_TRUE(pairs);
  EXPECT_GT(pairs.value(), 0);
  for (const double scale : {1.0, 1e-9}) {
    SCOPED_TRACE(scale);
    PipelineOptions p;
    p.input = path;
    p.load.scale = scale;
    p.grid.resolution = 8;
    p.extraction.parts = 3;
    std::vector<std::string> messages;
    for (const bool beside : {true, false}) {
      p.self_check_beside = beside;
      auto run = run_pipeline(p);
      ASSERT_FALSE(run);
      EXPECT_EQ(run.error().code, ErrorCode::InvalidInput);
      messages.push_back(run.error().message);
    }
    EXPECT_EQ(messages[0], messages[1]);
    EXPECT_NE(messages[0].find("poke.obj: self-intersections: "), std::string::npos) << messages[0];
  }
}

// From LoadOptions::defer_below_faces faces on the test stays in the load (the 1M-triangle
// Buddha head's would outlast its deformation): the load then reports what it finds. (What
// a run does with the load's error is the test above's; whether the pipeline skips the test
// beside for such a mesh shows only in its time, `scripts/bench million`.)
TEST(SelfCheckBeside, ALargeMeshIsTestedInTheLoad) {
  test::TempDir tmp;
  const std::string poke = tmp.file("poke.obj"), cube = tmp.file("cube.obj");
  test::write_obj(poke, test::append(test::make_box({0, 0, 0}, {10, 10, 10}), test::make_box({8, 3, 3}, {12, 6, 6})));
  test::write_obj(cube, test::make_box({0, 0, 0}, {10, 10, 10}));
  LoadOptions o;
  o.defer_self_intersections = true;
  o.defer_below_faces = 12;  // the cube's 12 faces and the poking bar's 24 count as large
  auto clean = load_mesh(cube, o);
  ASSERT_TRUE(clean) << clean.error().message;
  EXPECT_EQ(clean.value().report.defects.self_intersecting_pairs, 0);  // tested, not -1
  auto broken = load_mesh(poke, o);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("poke.obj: self-intersections: "), std::string::npos) << broken.error().message;
  o.defer_below_faces = 13;
  auto deferred = load_mesh(cube, o);
  ASSERT_TRUE(deferred);
  EXPECT_EQ(deferred.value().report.defects.self_intersecting_pairs, -1);
  // Only a check after the test left out sends load_mesh to check the file again in full:
  // a defect found before it (an open box) is the full check's error already.
  o.defer_below_faces = kDeferSelfIntersectionsBelow;
  const std::string open_box = tmp.file("open.obj");
  RawMesh open = test::make_box({0, 0, 0}, {10, 10, 10});
  open.triangles.pop_back();
  test::write_obj(open_box, open);
  EXPECT_FALSE(check_mesh_file(open_box, o).self_intersections_deferred);
  EXPECT_TRUE(check_mesh_file(poke, o).self_intersections_deferred);
}

}  // namespace
}  // namespace interlock
