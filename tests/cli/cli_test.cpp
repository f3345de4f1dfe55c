// The binary's contract: exit codes, stdout/stderr discipline, --help, --json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli/parse_args.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::run_interlock;

TEST(Cli, HelpDocumentsEveryOptionAndTheExitCodes) {
  test::CommandResult r = run_interlock({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.err.empty());
  for (const std::string& name : cli::long_option_names())
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " is missing from --help";
  for (const char* section : {"SYNOPSIS", "OPTIONS", "EXIT STATUS", "EXAMPLES"})
    EXPECT_NE(r.out.find(section), std::string::npos) << section;
  for (int code = 0; code <= 5; ++code)
    EXPECT_NE(r.out.find("    " + std::to_string(code) + "   "), std::string::npos) << code;
}

TEST(Cli, UsageErrorsExitWith1) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--frobnicate", "x.stl"}, {}, {"--unit", "furlong", "x.stl"}, {"--scale", "-2", "x.stl"},
           {"--scale", "nan", "x.stl"}, {"a.stl", "b.stl"}}) {
    test::CommandResult r = run_interlock(args);
    EXPECT_EQ(r.exit_code, 1) << (args.empty() ? "" : args[0]) << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, MissingFileExitsWith2) {
  test::CommandResult r = run_interlock({"/nonexistent/nope.stl"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: nope.stl: cannot open: no such file\n");
}

TEST(Cli, CheckJsonReportsTheSolid) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(10, 3, 32, 16));
  test::CommandResult r = run_interlock({"--check", "--json", "--unit", "cm", d.file("t.stl")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["verdict"], "ok");
  EXPECT_EQ(j["format"], "STL");
  EXPECT_EQ(j["vertices"], 32 * 16);
  EXPECT_EQ(j["triangles"], 2 * 32 * 16);
  EXPECT_EQ(j["genus"], 1);
  EXPECT_EQ(j["components"], 1);
  EXPECT_DOUBLE_EQ(j["mm_per_unit"].get<double>(), 10.0);
  EXPECT_NEAR(j["bbox_mm"][1][0].get<double>(), 130.0, 1e-3);  // (10 + 3) cm
}

TEST(Cli, CheckReportsABadFileOnStdoutAndTheErrorOnStderr) {
  test::TempDir d;
  RawMesh open = test::make_box({0, 0, 0}, {1, 1, 1});
  open.triangles.pop_back();
  test::write_off(d.file("open.off"), open);
  test::CommandResult r = run_interlock({"--check", "--json", d.file("open.off")});
  EXPECT_EQ(r.exit_code, 2);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["defects"]["boundary_edges"], 3);
  EXPECT_EQ(r.err, "error: open.off: open boundary: 1 hole, 3 boundary edges\n");
}

TEST(Cli, RunReportsVoxelizationAsJsonAndDumpsFiles) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  const std::string dump = d.file("dump");
  test::CommandResult r = run_interlock({d.file("t.stl"), "--resolution", "10", "--json", "--dump-dir", dump, "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "interlock-report");
  EXPECT_EQ(j["grid"]["dims"][0], 10);
  EXPECT_EQ(j["grid"]["dims"][1], 10);
  EXPECT_EQ(j["options"]["seed"], 3);
  EXPECT_EQ(j["voxels"]["tiny"], 0);
  EXPECT_EQ(j["voxels"]["disconnected"], 0);
  const int64_t total = j["voxels"]["total"];
  EXPECT_EQ(j["voxels"]["internal"].get<int64_t>() + j["voxels"]["boundary"].get<int64_t>(), total);
  EXPECT_GT(j["timings_s"]["total"].get<double>(), 0);
  // The dump holds one 8-vertex cube per non-empty voxel.
  std::ifstream ply(dump + "/voxels.ply");
  std::string line;
  int64_t vertices = -1;
  while (std::getline(ply, line) && line != "end_header")
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoll(line.substr(15));
  EXPECT_EQ(vertices, 8 * total);
  EXPECT_TRUE(std::filesystem::exists(dump + "/voxels_before.ply"));
  EXPECT_TRUE(std::filesystem::exists(dump + "/deformed_model.ply"));
  // Same seed, same report (timings aside).
  test::CommandResult again = run_interlock({d.file("t.stl"), "--resolution", "10", "--json", "--seed", "3"});
  auto j2 = nlohmann::json::parse(again.out);
  j2.erase("timings_s");
  j2.erase("peak_rss_kib");
  auto j1 = j;
  j1.erase("timings_s");
  j1.erase("peak_rss_kib");
  EXPECT_EQ(j1.dump(), j2.dump());
}

TEST(Cli, VersionExitsWith0) {
  test::CommandResult r = run_interlock({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("interlock ", 0), 0u);
}

}  // namespace
}  // namespace interlock
