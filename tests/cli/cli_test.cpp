// The binary's contract: exit codes, stdout/stderr discipline, --help, --json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

TEST(Cli, VersionExitsWith0) {
  test::CommandResult r = run_interlock({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("interlock ", 0), 0u);
}

}  // namespace
}  // namespace interlock
