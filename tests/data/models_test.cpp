// The shared real models load with the counts of ../shared/data/models/SOURCES.md, and
// every broken mesh of ../shared/data/bad is rejected by the binary with its defect named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

struct ModelFacts {
  const char* file;
  int64_t vertices;  // after welding, before repair
  int64_t faces;
  int64_t genus;
  bool repaired;
  Vec3 min, max;  // SOURCES.md bounding box (world space for duck.glb)
};

// From ../shared/data/models/SOURCES.md (the table and the bounding boxes).
const ModelFacts kModels[] = {
    {"duck.glb", 2108, 4212, 0, true, {-0.693, 0.099, -0.613}, {0.962, 1.640, 0.539}},
    {"duck.obj", 3290, 6576, 0, false, {-0.837, -0.906, -1.000}, {0.837, 0.906, 1.000}},
    {"bimba.obj", 15653, 31302, 0, false, {-0.883, -1.000, -0.549}, {0.883, 1.000, 0.549}},
    {"max_planck.obj", 5272, 10540, 0, false, {-65.80, -195.66, -39.81}, {126.92, 144.48, 204.41}},
    {"bunny.obj", 15002, 30000, 0, false, {-1.000, -0.991, -0.775}, {1.000, 0.991, 0.775}},
    {"rabbit.off", 453, 902, 0, false, {-0.460, -0.667, -0.959}, {0.467, 0.777, 1.016}},
    {"buddha_head.obj", 31342, 62680, 0, false, {-0.779, -1.000, -0.940}, {0.779, 1.000, 0.940}},
    {"vase.obj", 5922, 11840, 0, false, {-0.618, -1.000, -0.618}, {0.618, 1.000, 0.618}},
    {"pumpkin.obj", 5002, 10000, 0, true, {-1.000, -0.864, -0.972}, {1.000, 0.864, 0.972}},
    {"ring.obj", 10000, 20000, 1, false, {-1.000, -0.375, -1.000}, {1.000, 0.375, 1.000}},
    {"ball.off", 1900, 3796, 0, false, {-10.913, -6.920, -6.928}, {2.915, 6.923, 6.927}},
    {"torus.stl", 1536, 3072, 1, false, {-14.27, -14.27, 0.00}, {14.27, 14.27, 5.66}},
    {"fertility.off", 4494, 9000, 4, false, {-75.66, -76.53, -36.82}, {123.54, 67.78, 36.45}},
    {"fixed_top.ply", 2374, 4772, 7, false, {-60.00, 0.00, -60.00}, {60.00, 10.00, 60.00}},
};

void PrintTo(const ModelFacts& m, std::ostream* os) { *os << m.file; }

std::string models_dir() {
  const std::string d = test::shared_data_dir();
  return d.empty() ? d : d + "/models";
}

class SharedModel : public ::testing::TestWithParam<ModelFacts> {};

TEST_P(SharedModel, LoadsWithTheDocumentedCounts) {
  const ModelFacts& m = GetParam();
  if (models_dir().empty()) GTEST_SKIP() << "../shared/data is absent: shared model tests skipped";
  MeshCheck c = check_mesh_file(models_dir() + "/" + m.file, {});
  ASSERT_TRUE(c.mesh) << m.file << ": " << c.report.verdict;
  EXPECT_EQ(c.report.input_vertices, m.vertices);
  EXPECT_EQ(c.report.input_triangles, m.faces);
  EXPECT_EQ(c.report.genus, m.genus);
  EXPECT_EQ(c.report.components, 1);
  EXPECT_EQ(c.report.defects.boundary_edges, 0);
  EXPECT_EQ(c.report.defects.nonmanifold_edges, 0);
  EXPECT_EQ(c.report.defects.nonmanifold_vertices, 0);
  EXPECT_EQ(c.report.defects.inconsistent_edges, 0);
  EXPECT_EQ(c.report.flipped_components, 0);
  EXPECT_GT(c.report.volume_mm3, 0);
  EXPECT_EQ(c.report.verdict, m.repaired ? "ok (repaired)" : "ok");
  if (m.repaired) {
    EXPECT_GT(c.report.defects.self_intersecting_pairs, 0);
    EXPECT_GT(c.report.repaired_faces_removed, 0);
    // A local repair: the face count barely moves.
    EXPECT_LE(std::abs(c.report.triangles - m.faces), 20);
  } else {
    EXPECT_EQ(c.report.defects.self_intersecting_pairs, 0);
    EXPECT_EQ(c.report.vertices, m.vertices);
  }
  const Vec3 size = m.max - m.min;
  const double tol = 0.002 * std::max({size.x, size.y, size.z});
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(c.report.bbox_mm.min[a], m.min[a], tol) << m.file << " axis " << a;
    EXPECT_NEAR(c.report.bbox_mm.max[a], m.max[a], tol) << m.file << " axis " << a;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, SharedModel, ::testing::ValuesIn(kModels),
                         [](const auto& param_info) {
                           std::string n = param_info.param.file;
                           std::replace(n.begin(), n.end(), '.', '_');
                           return n;
                         });

TEST(SharedModels, EveryFileInTheFolderIsCovered) {
  if (models_dir().empty()) GTEST_SKIP() << "../shared/data is absent";
  for (const auto& e : std::filesystem::directory_iterator(models_dir())) {
    const std::string name = e.path().filename().string();
    if (name == "SOURCES.md") continue;
    EXPECT_TRUE(std::any_of(std::begin(kModels), std::end(kModels),
                            [&](const ModelFacts& m) { return name == m.file; }))
        << name << " has no expected counts in this test";
  }
}

struct BadFacts {
  const char* file;
  const char* defect;  // what the one-line error must say
};

const BadFacts kBad[] = {
    {"elephant_with_holes.off", "open boundary: 106 holes, 1353 boundary edges"},
    {"cow_self_intersecting.off", "self-intersections: 101 face pairs"},
    {"blobby_flipped_faces.off", "inconsistent orientation: 3069 edges join faces of opposite orientation"},
    {"two_cubes_shared_edge.stl", "non-manifold edges: 1; non-manifold vertices: 2"},
    {"turtle_broken.off", "open boundary: 7 holes, 99 boundary edges; non-manifold edges: 4; non-manifold vertices: 6"},
};

void PrintTo(const BadFacts& b, std::ostream* os) { *os << b.file; }

class BadMesh : public ::testing::TestWithParam<BadFacts> {};

TEST_P(BadMesh, IsRejectedWithExitCode2AndOneLineNamingTheDefect) {
  const BadFacts& b = GetParam();
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent: bad-input tests skipped";
  test::CommandResult r = test::run_interlock({dir + "/bad/" + b.file});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind(std::string("error: ") + b.file + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(b.defect), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(AllBad, BadMesh, ::testing::ValuesIn(kBad), [](const auto& param_info) {
  std::string n = param_info.param.file;
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
});

TEST(SharedBad, EveryFileInTheFolderIsCovered) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  for (const auto& e : std::filesystem::directory_iterator(dir + "/bad")) {
    const std::string name = e.path().filename().string();
    if (name == "SOURCES.md") continue;
    EXPECT_TRUE(std::any_of(std::begin(kBad), std::end(kBad), [&](const BadFacts& b) { return name == b.file; }))
        << name;
  }
}

}  // namespace
}  // namespace interlock

namespace interlock {
namespace {

// The automatic part count moves to a finer grid when no count works at the default
// resolution: Fertility at 200 mm has 17 internal voxels at 12 (no layout for any count)
// and splits into parts that fit 170 mm at 18.
TEST(SharedModels, AutomaticCountTriesAFinerGridForAThinModel) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::TempDir d;
  test::CommandResult r =
      test::run_interlock({dir + "/models/fertility.off", "--longest", "200", "-o", d.file("out"), "--timings"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The report lists the counts of every grid tried, the coarse one's first.
  EXPECT_NE(r.out.find("part count   automatic: resolution 12: 2 (no)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; resolution 18: 2 (ok)"), std::string::npos) << r.out;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["part_count"]["tried"].front()["resolution"], 12);
  EXPECT_NE(j["part_count"]["tried"].front()["outcome"], "ok");
  EXPECT_EQ(j["part_count"]["tried"].back()["resolution"], 18);
  EXPECT_EQ(j["part_count"]["tried"].back()["outcome"], "ok");
  // The grid of 12's time is in the timings (--timings), first, so that they add up to the run.
  ASSERT_TRUE(j.contains("timings_s"));
  ASSERT_TRUE(j["timings_s"].contains("earlier grids")) << j["timings_s"].dump();
  EXPECT_GT(j["timings_s"]["earlier grids"].get<double>(), 0);
  EXPECT_NE(r.out.find("time         earlier grids "), std::string::npos) << r.out;
  for (const auto& part : j["parts"])
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(part["bbox_mm"][1][a].get<double>() - part["bbox_mm"][0][a].get<double>(), 170.0);
}

// The run report's search seconds count every grid's work, not only the grid that found
// the parts: Fertility's grid of 12 fails every count it tries before the grid of 18
// finds 2 parts (after almost no work: 0.004 s by itself), and each failure's counted
// seconds are in its outcome ("... found in 1.2 s").
TEST(SharedModels, TheSearchSecondsCountEveryGridTried) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::CommandResult r = test::run_interlock({dir + "/models/fertility.off", "--longest", "200", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  double failed = 0;
  int failures = 0;
  for (const auto& t : j["part_count"]["tried"]) {
    const std::string outcome = t["outcome"];
    const size_t at = outcome.find(" found in ");
    if (t["resolution"] != 12 || at == std::string::npos) continue;
    failed += std::stod(outcome.substr(at + 10));
    ++failures;
  }
  ASSERT_GE(failures, 2) << j["part_count"].dump();
  EXPECT_EQ(j["part_count"]["tried"].back()["resolution"], 18);
  const double counted = j["parts"]["search_counted_s"];
  EXPECT_GE(counted, failed - 0.05 * failures);  // each outcome rounds to 0.1 s
  EXPECT_LE(counted, 1.01 * j["options"]["time_limit_s"].get<double>());  // the run's whole budget
}

// A tight volume: the torus at 300 mm into the MINI (170 mm with the margin) needs three
// to four times the lower bound of 4 parts. The counts climb by half as many again after
// each failure, and the count found is bisected down: what is kept is the smallest count
// that worked on its grid, every count tried below it failed, and every part fits.
TEST(SharedModels, AutomaticCountClimbsAndBisectsInATightVolume) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::TempDir d;
  test::CommandResult r =
      test::run_interlock({dir + "/models/torus.stl", "--longest", "300", "--printer", "mini", "-o", d.file("out")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  const auto& tried = j["part_count"]["tried"];
  const int kept = j["part_count"]["parts"];
  const int grid = tried.back()["resolution"];
  EXPECT_EQ(tried.front()["parts"], 4);  // ceil(300/170 x 300/170 x 1)
  EXPECT_GE(kept, 8);
  int climbing = 0;  // the last count of the climb on the current grid
  bool found = false;
  for (const auto& t : tried) {
    const int n = t["parts"], res = t["resolution"];
    const bool ok = t["outcome"] == "ok";
    if (res != grid) {
      EXPECT_FALSE(ok) << n << " at " << res;  // a grid that found a count ends the search
      continue;
    }
    if (!found) {
      // The climb: the lower bound, then each count from the last one.
      EXPECT_EQ(n, climbing == 0 ? 4 : next_auto_count(climbing, 30)) << n;
      climbing = n;
      found = ok;
      continue;
    }
    // The bisection: below the count found so far, above the largest failure.
    EXPECT_LT(n, climbing) << n;
    if (ok) climbing = n;
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(kept, climbing);
  for (const auto& t : tried)
    if (t["resolution"] == grid && t["parts"].get<int>() < kept) {
      EXPECT_NE(t["outcome"], "ok") << t["parts"];
    }
  ASSERT_EQ(j["parts"].size(), size_t(kept));
  for (const auto& part : j["parts"])
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(part["bbox_mm"][1][a].get<double>() - part["bbox_mm"][0][a].get<double>(), 170.0);
}

/// A shared model (by file name) at 300 mm into the MINI with no other option but `seed`
/// (0: the default), written to
/// d/out: the run's output and its assembly.json. Skips without ../shared/data and under a
/// sanitizer (75 s of counted search: 15 min under ASan; the release run has it); the
/// assembly stays null when skipped or failed (the failure reported here). Every run
/// here splits only with the time held back (kClosestRetryShare).
struct MiniRun {
  test::TempDir d;
  test::CommandResult run;
  nlohmann::json assembly;
};
void split_into_the_mini(const std::string& model, MiniRun& m, int seed = 0) {
  test::TempDir& d = m.d;
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  if (test::under_sanitizer()) GTEST_SKIP() << "75 s of counted search: the release run has it (15 min under ASan)";
  std::vector<std::string> args{dir + "/models/" + model, "--longest", "300", "--printer", "mini", "-o", d.file("out")};
  if (seed > 0) args.insert(args.end(), {"--seed", std::to_string(seed)});
  m.run = test::run_interlock(args);
  ASSERT_EQ(m.run.exit_code, 0) << m.run.err;
  EXPECT_NE(m.run.out.find("(ok, again)"), std::string::npos) << m.run.out;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  // The last count tried had the time held back, and it is the only one that worked.
  const auto& tried = j["part_count"]["tried"];
  ASSERT_GE(tried.size(), 2u);
  EXPECT_EQ(tried.back()["again"], true);
  EXPECT_EQ(tried.back()["outcome"], "ok");
  EXPECT_EQ(j["part_count"]["parts"], tried.back()["parts"]);
  for (size_t i = 0; i + 1 < tried.size(); ++i) {
    EXPECT_EQ(tried[i]["again"], false);
    EXPECT_NE(tried[i]["outcome"], "ok");
  }
  m.assembly = j;
}

/// Every part of d/out fits 170 mm on each axis, and the folder passes the verifier as a
/// user runs it (the part files read back, the layout and the build volume checked).
void expect_parts_fit_and_verify(const nlohmann::json& j, size_t parts, test::TempDir& d) {
  ASSERT_EQ(j["parts"].size(), parts);
  for (const auto& part : j["parts"])
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(part["bbox_mm"][1][a].get<double>() - part["bbox_mm"][0][a].get<double>(), 170.0);
  const test::CommandResult r = test::run_interlock({"verify", d.file("out")});
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// The pumpkin at 300 mm into the MINI with no option but seed 4 (issue 9): no grid's counts
// fit in their shares; its 27 parts at resolution 12 left three boundary voxels, and the
// fifth of the time held back for that closest attempt splits it. Without the second try
// the run ends with exit 3. (The default seed showed this, 27 parts leaving one voxel,
// until the voxels in a leftover's way could move: its 27 parts now split at once.)
TEST(SharedModels, TheClosestAttemptIsTriedAgainWithTheTimeHeldBack) {
  MiniRun m;
  split_into_the_mini("pumpkin.obj", m, 4);
  if (m.assembly.is_null()) return;  // skipped, or failed above
  const auto& tried = m.assembly["part_count"]["tried"];
  const auto& last = tried.back();
  // The count and grid tried again are the ones that came closest before: a failure that
  // left voxels unattached.
  int first_tries = 0;
  for (size_t i = 0; i + 1 < tried.size(); ++i) {
    if (tried[i]["parts"] == last["parts"] && tried[i]["resolution"] == last["resolution"]) {
      ++first_tries;
      EXPECT_NE(tried[i]["outcome"].get<std::string>().find(kUnattachedPhrase), std::string::npos);
    }
  }
  EXPECT_EQ(first_tries, 1);
  expect_parts_fit_and_verify(m.assembly, last["parts"].get<size_t>(), m.d);
}

// The ball at 300 mm into the MINI with no option (issue 9): every grid's climb ends at 32
// in its time and no attempt comes within 40 voxels, so the held-back time goes to the
// middle grid's next count, which splits it. Without that the run ends with exit 3.
TEST(SharedModels, TheMiddleGridClimbsOnWithTheTimeHeldBack) {
  MiniRun m;
  split_into_the_mini("ball.off", m);
  if (m.assembly.is_null()) return;  // skipped, or failed above
  const auto& tried = m.assembly["part_count"]["tried"];
  const auto& last = tried.back();
  EXPECT_EQ(last["resolution"], 18);
  // Its count is the one after the largest the grid of 18 tried, and no attempt before
  // it came close enough for a second try of its own.
  int largest = 0;
  for (size_t i = 0; i + 1 < tried.size(); ++i) {
    if (tried[i]["resolution"] == 18) largest = std::max(largest, tried[i]["parts"].get<int>());
    const std::string outcome = tried[i]["outcome"].get<std::string>();
    if (outcome.find(kUnattachedPhrase) != std::string::npos) {
      EXPECT_GT(std::stoi(outcome), kRoomVoxels) << outcome;
    }
  }
  EXPECT_EQ(last["parts"].get<int>(), next_auto_count(largest, PipelineOptions{}.max_auto_parts));
  expect_parts_fit_and_verify(m.assembly, last["parts"].get<size_t>(), m.d);
}

}  // namespace
}  // namespace interlock
