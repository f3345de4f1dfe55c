// The binary's contract: exit codes, stdout/stderr discipline, --help, --json.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <utility>

#include "cli/parse_args.h"
#include "cli/print_report.h"
#include "interlock/assembly_file.h"
#include "interlock/pipeline.h"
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
           {"--scale", "nan", "x.stl"}, {"a.stl", "b.stl"}, {"x.stl", "--timings", "--reproducible"}}) {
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
  test::CommandResult r =
      run_interlock({d.file("t.stl"), "--resolution", "16", "--parts", "4", "--json", "--dump-dir", dump, "--seed", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "interlock-report");
  EXPECT_EQ(j["grid"]["dims"][0], 16);
  EXPECT_EQ(j["grid"]["dims"][1], 16);
  // Four verified parts: their internal cores add up to the internal volume, and with the
  // attached boundary voxels they hold every voxel.
  EXPECT_EQ(j["parts"]["count"], 4);
  EXPECT_EQ(j["parts"]["verified"], true);
  int64_t in_parts = 0, all = 0;
  for (const auto& part : j["parts"]["list"]) {
    in_parts += part["internal_voxel_count"].get<int64_t>();
    all += part["voxel_count"].get<int64_t>();
  }
  EXPECT_EQ(in_parts + j["parts"]["unassigned_internal_voxels"].get<int64_t>(), j["voxels"]["internal"].get<int64_t>());
  EXPECT_EQ(all, j["voxels"]["total"].get<int64_t>());
  EXPECT_EQ(j["parts"]["attach"]["unattached"], 0);
  EXPECT_TRUE(j["parts"]["list"][3]["removal_direction"].is_null());  // the last part stays
  EXPECT_TRUE(std::filesystem::exists(dump + "/parts.ply"));
  EXPECT_EQ(j["options"]["seed"], 3);
  EXPECT_EQ(j["voxels"]["tiny"], 0);
  EXPECT_EQ(j["voxels"]["disconnected"], 0);
  const int64_t total = j["voxels"]["total"];
  EXPECT_EQ(j["voxels"]["internal"].get<int64_t>() + j["voxels"]["boundary"].get<int64_t>(), total);
  EXPECT_GT(j["timings_s"]["total"].get<double>(), 0);
  // The search's counted work: some, and (below) the same again with the same seed.
  EXPECT_GT(j["parts"]["search_counted_s"].get<double>(), 0);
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
  test::CommandResult again = run_interlock({d.file("t.stl"), "--resolution", "16", "--parts", "4", "--json", "--seed", "3"});
  auto j2 = nlohmann::json::parse(again.out);
  j2.erase("timings_s");
  j2.erase("peak_rss_kib");
  auto j1 = j;
  j1.erase("timings_s");
  j1.erase("peak_rss_kib");
  EXPECT_EQ(j1.dump(), j2.dump());
}

TEST(Cli, PrinterPresetsMarginAndTheDefaultBuildVolume) {
  test::CommandResult r = run_interlock({"--printer", "list"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("mk4        Prusa MK4 / MK4S               250 x 210 x 220"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ender3"), std::string::npos);
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  r = run_interlock({d.file("t.stl"), "--printer", "nope"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown printer 'nope'"), std::string::npos) << r.err;
  r = run_interlock({d.file("t.stl"), "--printer", "mini", "--build-volume", "100x100x100"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
  r = run_interlock({d.file("t.stl"), "--build-volume", "9x100x100"});  // 5 mm each side of 9 mm
  EXPECT_EQ(r.exit_code, 1);
  // Lengths in messages read as typed ("5 mm", not "5.000000 mm").
  EXPECT_NE(r.err.find("--margin 5 mm on each side leaves no room in the build volume (9 mm along one axis)"),
            std::string::npos)
      << r.err;
  // 13 mm less 5 mm each side holds no voxel of the 104 mm torus at 16 voxels (6.6 mm).
  r = run_interlock({d.file("t.stl"), "--resolution", "16", "--parts", "4", "--build-volume", "300x300x13"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the build volume is too small for the voxel size: 3 mm holds not one voxel of 6."), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("; use a larger --resolution or a smaller --voxel-size"), std::string::npos) << r.err;
  // No printer option: a 180 mm cube less 5 mm each side; the 208 mm torus must be cut so
  // that every part fits 170 mm, and the report says where the volume came from.
  r = run_interlock({d.file("t.stl"), "--scale", "2", "--resolution", "16", "--parts", "6", "-o", d.file("out")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("build volume 170.0 x 170.0 x 170.0 mm per part (the default, no --printer given"),
            std::string::npos)
      << r.out;
  // The summary names every file the folder got, and counts in the singular when it is one.
  EXPECT_NE(r.out.find("written      6 parts (part_NN.stl assembled, print/part_NN.stl turned for printing), parts.3mf, "
                       "assembly.glb, preview.png and assembly.json in " + d.file("out")),
            std::string::npos)
      << r.out;
  for (const char* f : {"parts.3mf", "assembly.glb", "preview.png", "assembly.json", "print/part_06.stl"})
    EXPECT_TRUE(std::filesystem::exists(d.file("out/") + f)) << f;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(attached in (1 pass[^e]|([02-9]|[0-9][0-9]+) passes))"))) << r.out;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["build_volume"]["printer"], "default");
  EXPECT_EQ(j["build_volume"]["usable_mm"][0], 170.0);
  for (const auto& part : j["parts"]) {
    std::array<double, 3> size{};
    for (int a = 0; a < 3; ++a) size[size_t(a)] = part["bbox_mm"][1][a].get<double>() - part["bbox_mm"][0][a].get<double>();
    EXPECT_LE(*std::max_element(size.begin(), size.end()), 170.0);
  }
  EXPECT_GT(j["input"]["sha256"].get<std::string>().size(), 0u);
  // Assembly: the base first, the key last, each inserted against its removal direction.
  const auto& steps = j["assembly_steps"];
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(steps[0]["action"], "place");
  EXPECT_EQ(steps[0]["part"], 6);
  for (size_t i = 1; i < 6; ++i) {
    const int part = steps[i]["part"];
    EXPECT_EQ(part, int(6 - i));
    const std::string removal = j["parts"][size_t(part - 1)]["removal_direction"];
    std::string insert = steps[i]["direction"];
    EXPECT_EQ(insert.substr(1), removal.substr(1));
    EXPECT_NE(insert[0], removal[0]);
    EXPECT_FALSE(steps[i]["touches"].empty());
  }
  EXPECT_NE(steps[5]["text"].get<std::string>().find("(the key"), std::string::npos);
  // A preset without margin is the slicer's volume itself.
  test::write_binary_stl(d.file("b.stl"), test::make_box({0, 0, 0}, {100, 60, 40}));
  r = run_interlock({d.file("b.stl"), "--printer", "MK4", "--margin", "0", "--resolution", "10", "--parts", "3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto k = nlohmann::json::parse(r.out);
  EXPECT_EQ(k["build_volume"]["printer"], "mk4");
  EXPECT_EQ(k["build_volume"]["usable_mm"], nlohmann::json::parse("[250.0, 210.0, 220.0]"));
  r = run_interlock({d.file("b.stl"), "--printer", "none", "--resolution", "10", "--parts", "3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["build_volume"]["usable_mm"].is_null());
}

// A long automatic climb is not silent: one progress line per count tried, in the order
// of the report's counts (the CLI prints them on stderr once the run has taken a second).
TEST(Cli, TheAutomaticCountReportsEachCountAsItIsTried) {
  test::TempDir d;
  test::write_binary_stl(d.file("bar.stl"), test::make_box({0, 0, 0}, {200, 120, 100}));
  PipelineOptions p;
  p.input = d.file("bar.stl");
  p.grid.resolution = 12;
  p.auto_parts = true;
  p.build_volume_mm = {110, 110, 110};  // 2 parts cannot hold 200 mm: the count climbs
  p.stop_before_csg = true;
  p.extraction.time_limit_s = 60;  // as the CLI's
  std::vector<std::string> lines;
  p.on_progress = [&](const std::string& line) { lines.push_back(line); };
  auto r = run_pipeline(p);
  ASSERT_TRUE(r) << r.error().message;
  const auto& tried = r.value().counts_tried;
  ASSERT_GE(tried.size(), 2u);
  ASSERT_EQ(lines.size(), tried.size());
  for (size_t i = 0; i < tried.size(); ++i) {
    const std::string head = "resolution 12, " + std::to_string(tried[i].parts) + " parts: ";
    EXPECT_EQ(lines[i].rfind(head, 0), 0u) << lines[i];
    EXPECT_EQ(lines[i] == head + "found", tried[i].outcome == "ok") << lines[i] << " / " << tried[i].outcome;
  }
  // The four corners of its 200 x 120 face rule out 2 and 3, which the climb from 2 (2, 3,
  // 5, 8) skips: 5 first, then 8, and the bisection stays above 3.
  EXPECT_EQ(r.value().cells_apart, 4);
  EXPECT_EQ(tried.front().parts, 5);
  for (const auto& t : tried) EXPECT_GE(t.parts, 4);
  EXPECT_EQ(lines.back(), "resolution 12, " + std::to_string(r.value().parts.layout.part_count) + " parts: found");
  // The bisection ran the extraction more than once: the summary's time line names each
  // stage once (the JSON report sums them the same way).
  std::ostringstream summary;
  cli::print_pipeline_summary(summary, r.value());
  const std::string text = summary.str(), time = text.substr(text.find("\ntime "));
  EXPECT_GE(std::count_if(r.value().timings.begin(), r.value().timings.end(),
                          [](const StageTime& t) { return t.stage == "extract+attach"; }),
            2)
      << time;
  EXPECT_EQ(time.find(" extract+attach "), time.rfind(" extract+attach ")) << time;
  EXPECT_NE(time.find(" extract+attach "), std::string::npos) << time;
}

// Without --parts the count is the smallest that fits, from the box-volume lower bound.
TEST(Cli, AutomaticPartCountIsTheSmallestThatFits) {
  test::TempDir d;
  test::write_binary_stl(d.file("bar.stl"), test::make_box({0, 0, 0}, {200, 120, 100}));
  test::CommandResult r = run_interlock({d.file("bar.stl"), "--resolution", "12", "-o", d.file("out")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  const auto& count = j["part_count"];
  EXPECT_EQ(count["automatic"], true);
  ASSERT_FALSE(count["tried"].empty());
  EXPECT_EQ(count["tried"][0]["parts"], 2);  // ceil(200 / 170) x 1 x 1
  // The kept count worked; every count tried below it failed.
  int ok = 0;
  for (const auto& t : count["tried"]) {
    if (t["outcome"] == "ok") ok += t["parts"] == count["parts"];
    const bool below = t["parts"].get<int>() < count["parts"].get<int>();
    EXPECT_TRUE(!below || t["outcome"] != "ok") << t["parts"];
  }
  EXPECT_EQ(ok, 1);
  EXPECT_EQ(j["parts"].size(), count["parts"].get<size_t>());
  EXPECT_EQ(j["options"]["parts"], "auto");
  for (const auto& part : j["parts"])
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(part["bbox_mm"][1][a].get<double>() - part["bbox_mm"][0][a].get<double>(), 170.0);
  EXPECT_NE(r.out.find("part count   automatic: resolution 12: 2"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("earlier grids"), std::string::npos) << r.out;  // --resolution: one grid
  // With --voxel-size the counts name the grid's own voxels along the longest side, not
  // --resolution's default 12.
  r = run_interlock({d.file("bar.stl"), "--voxel-size", "9", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = nlohmann::json::parse(r.out);
  const auto& dims = v["grid"]["dims"];
  EXPECT_EQ(v["part_count"]["tried"][0]["resolution"], std::max({dims[0].get<int>(), dims[1].get<int>(), dims[2].get<int>()}));
  EXPECT_NE(v["part_count"]["tried"][0]["resolution"], 12);
  r = run_interlock({d.file("bar.stl"), "--resolution", "12", "--parts", "3", "--printer", "none", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["part_count"]["automatic"], false);
  EXPECT_EQ(nlohmann::json::parse(r.out)["part_count"]["parts"], 3);
}

// A model that fits the build volume as it is: the smallest count is 1, the model itself
// (no voxels, no CSG), written and checked like any part; --parts splits it anyway.
TEST(Cli, AModelThatFitsStaysWhole) {
  test::TempDir d;
  const RawMesh box = test::make_box({0, 0, 0}, {160, 60, 40});
  test::write_binary_stl(d.file("b.stl"), box);
  test::CommandResult r = run_interlock({d.file("b.stl"), "-o", d.file("out")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("part count   automatic: 1 (the model fits the build volume as it is"), std::string::npos) << r.out;
  std::ifstream in(d.file("out/assembly.json"));
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["whole_model"], true);
  EXPECT_EQ(j["part_count"]["parts"], 1);
  EXPECT_TRUE(j["grid"].is_null());
  EXPECT_TRUE(j["verified"].is_null());  // nothing interlocks: nothing was verified
  ASSERT_EQ(j["parts"].size(), 1u);
  EXPECT_NEAR(j["parts"][0]["volume_mm3"].get<double>(), 160.0 * 60 * 40, 1e-6);
  EXPECT_NEAR(j["parts"][0]["print"]["bed_area_mm2"].get<double>(), 160.0 * 60, 1e-6);  // the largest face down
  ASSERT_EQ(j["assembly_steps"].size(), 1u);
  EXPECT_EQ(j["assembly_steps"][0]["action"], "place");
  for (const char* f : {"part_01.stl", "print/part_01.stl", "parts.3mf", "assembly.glb", "preview.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(d.file(std::string("out/") + f))) << f;
  auto back = read_assembly(d.file("out"));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(back.value().whole);
  r = run_interlock({"verify", d.file("out")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("verified: 1 part, the model whole"), std::string::npos) << r.out;
  // The part file is still checked: one that no longer fits fails.
  test::write_binary_stl(d.file("out/part_01.stl"), test::make_box({0, 0, 0}, {180, 60, 40}));
  r = run_interlock({"verify", d.file("out")});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.err.find("more than the build volume"), std::string::npos) << r.err;
  // A small model warns about its unit; --parts splits a model that fits.
  test::write_binary_stl(d.file("s.stl"), test::make_box({0, 0, 0}, {4, 2, 2}));
  r = run_interlock({d.file("s.stl"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("only 4 mm long"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["parts"]["whole_model"], true);
  r = run_interlock({d.file("b.stl"), "--parts", "2", "--resolution", "12", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["parts"]["count"], 2);
  EXPECT_EQ(nlohmann::json::parse(r.out)["part_count"]["whole_model"], false);
}

TEST(Cli, VersionExitsWith0) {
  test::CommandResult r = run_interlock({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("interlock ", 0), 0u);
}

}  // namespace
}  // namespace interlock

namespace interlock {
namespace {

// The default --time-limit: 60 s for the grids, and with the automatic count and grid a
// fifth more held back for the closest attempt's second try; a given limit is kept.
TEST(Cli, TheDefaultTimeLimitHoldsBackAFifthWhenCountAndGridAreAutomatic) {
  const auto limit = [](std::vector<const char*> args) {
    args.insert(args.begin(), "interlock");
    auto o = cli::parse_args(int(args.size()), args.data());
    EXPECT_TRUE(o) << (o ? "" : o.error().message);
    return o ? o.value().pipeline.extraction.time_limit_s : -1.0;
  };
  EXPECT_EQ(limit({"m.stl"}), kDefaultAutoTimeLimitS);
  EXPECT_EQ(kDefaultAutoTimeLimitS - kDefaultAutoTimeLimitS / kClosestRetryShare, kDefaultTimeLimitS);
  EXPECT_EQ(limit({"m.stl", "--parts", "4"}), kDefaultTimeLimitS);
  EXPECT_EQ(limit({"m.stl", "--resolution", "12"}), kDefaultTimeLimitS);
  EXPECT_EQ(limit({"m.stl", "--voxel-size", "5"}), kDefaultTimeLimitS);
  EXPECT_EQ(limit({"m.stl", "--time-limit", "30"}), 30.0);
}

TEST(Cli, TheThreadCountChangesNoByteOfTheFolder) {
  // Every step's result is the same on any number of threads (the search's lanes are kept
  // by counted work, loops write only their own slots): one thread, two, and the default
  // write the same folder. The torus's run deforms, searches, attaches, refines seams and
  // cuts, so each of the threaded steps is in it.
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  const std::vector<std::string> base = {d.file("t.stl"), "--resolution", "16", "--seed", "3", "--parts", "4"};
  std::vector<std::map<std::string, std::string>> folders;
  for (const char* threads : {"1", "2", ""}) {
    std::vector<std::string> a = base;
    const std::string out = d.file(std::string("out") + threads);
    a.insert(a.end(), {"-o", out});
    if (*threads) a.insert(a.end(), {"--threads", threads});
    test::CommandResult r = run_interlock(a);
    ASSERT_EQ(r.exit_code, 0) << threads << ": " << r.err;
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(out))
      if (e.is_regular_file()) files[std::filesystem::relative(e.path(), out).string()] = test::read_file(e.path().string());
    EXPECT_GE(files.size(), 9u);  // 4 parts, their print poses, assembly.json, ...
    folders.push_back(std::move(files));
  }
  EXPECT_TRUE(folders[0] == folders[1]) << "--threads 1 and --threads 2 wrote different folders";
  EXPECT_TRUE(folders[0] == folders[2]) << "--threads 1 and the default wrote different folders";
  for (const char* bad : {"0", "65", "two", "-1", "1.5"}) {
    test::CommandResult r = run_interlock({d.file("t.stl"), "--threads", bad});
    EXPECT_EQ(r.exit_code, 1) << bad;
    EXPECT_NE(r.err.find("--threads must be a whole number from 1 to 64"), std::string::npos) << bad << ": " << r.err;
  }
}

TEST(Cli, PartOptionsAreChecked) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--parts", "1"}, {"--group-size", "2"}, {"--build-volume", "100x100"},
        {"--build-volume", "100x-1x100"}, {"--time-limit", "0"}}) {
    std::vector<std::string> args{d.file("t.stl")};
    args.insert(args.end(), bad.begin(), bad.end());
    test::CommandResult r = run_interlock(args);
    EXPECT_EQ(r.exit_code, 1) << bad[0] << " " << bad[1];
    EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
  }
}

TEST(Cli, UsageErrorsSayWhatWasMeant) {
  // CLI11's own words ("The following argument was not expected: --part") as ours: the
  // nearest option when it is close, the one it begins, and none when two are as near.
  const std::vector<std::string> names = cli::long_option_names();
  const auto message = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "interlock");
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    auto r = cli::parse_args(int(argv.size()), argv.data());
    EXPECT_FALSE(r);
    return r ? std::string() : r.error().message;
  };
  EXPECT_EQ(message({"m.stl", "--part", "3"}), "unknown option --part; did you mean --parts? (see --help)");
  EXPECT_EQ(message({"m.stl", "--resolutoin", "4"}), "unknown option --resolutoin; did you mean --resolution? (see --help)");
  EXPECT_EQ(message({"m.stl", "--out", "x"}), "unknown option --out; did you mean --output? (see --help)");
  EXPECT_EQ(message({"m.stl", "--tiny", "3"}), "unknown option --tiny (see --help)");  // -volume or -contact
  EXPECT_EQ(message({"m.stl", "--frobnicate"}), "unknown option --frobnicate (see --help)");
  EXPECT_EQ(message({"a.stl", "b.stl"}), "unexpected argument 'b.stl': interlock takes one INPUT file (see --help)");
  EXPECT_EQ(message({"m.stl", "--parts"}), "--parts needs a value (see --help)");
  EXPECT_EQ(message({"m.stl", "--longest", "3", "--longest", "4"}), "--longest is given 2 times; give it once");
  EXPECT_EQ(message({"m.stl", "--parts=3x"}), "--parts: '3x' is not a value it takes (see --help)");
  // Anything else passes through as it came.
  EXPECT_EQ(cli::usage_message("something new", names), "something new");
}

TEST(Cli, SeedsAreWholeNumbersAsTyped) {
  // CLI11 alone read "-5" as 2^64 - 5 and anything over 2^64 - 1 as 2^64 - 1: two seeds
  // typed differently gave the same parts without a word.
  EXPECT_EQ(cli::parse_whole_number("0"), 0u);
  EXPECT_EQ(cli::parse_whole_number("3"), 3u);
  EXPECT_EQ(cli::parse_whole_number("18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"", "-5", "+5", "18446744073709551616", "99999999999999999999999", "1.5", "1e3", "0x10", " 7"})
    EXPECT_FALSE(cli::parse_whole_number(bad).has_value()) << bad;
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  test::CommandResult r = run_interlock({d.file("t.stl"), "--seed", "-5"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--seed must be a whole number from 0 to 18446744073709551615 (got '-5')"), std::string::npos) << r.err;
  r = run_interlock({d.file("t.stl"), "--parts", "99999999999"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--parts: '99999999999' is not a value it takes (see --help)"), std::string::npos) << r.err;
  r = run_interlock({d.file("t.stl"), "--check", "--json", "--seed", "18446744073709551615"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Cli, OutputFolderIsWrittenWholeOrNotAtAll) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  const std::vector<std::string> base = {d.file("t.stl"), "--resolution", "16", "--seed", "3"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_interlock(a);
  };
  test::CommandResult r = with({"-o", d.file("out"), "--parts", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"part_01.stl", "part_04.stl", "assembly.json"})
    EXPECT_TRUE(std::filesystem::exists(d.file(std::string("out/") + f))) << f;
  EXPECT_NE(r.out.find("part_01.stl"), std::string::npos) << r.out;
  EXPECT_EQ(run_interlock({"verify", d.file("out")}).exit_code, 0);
  const auto j = nlohmann::json::parse(std::ifstream(d.file("out/assembly.json")));
  EXPECT_EQ(j["parts"].size(), 4u);
  EXPECT_EQ(j["clearance_mm"], 0.2);
  EXPECT_EQ(j["input"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_GT(j["parts"][0]["volume_mm3"].get<double>(), 0);
  // No wall times in the folder unless --timings: the same run gives the same bytes.
  EXPECT_FALSE(j.contains("timings_s"));
  const std::string first = test::read_file(d.file("out/assembly.json"));
  // An existing folder is kept unless --force; with --force it is replaced.
  test::write_text(d.file("out/mine.txt"), "keep");
  r = with({"-o", d.file("out"), "--parts", "4"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(d.file("out/mine.txt")));
  // A run that fails leaves the old folder as it was, even with --force, and no temporary.
  r = with({"-o", d.file("out"), "--force", "--parts", "30", "--time-limit", "1"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(std::filesystem::exists(d.file("out/mine.txt")));
  r = with({"-o", d.file("out"), "--force", "--parts", "4", "--reproducible"});  // still accepted: the default
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d.file("out/mine.txt")));
  EXPECT_TRUE(std::filesystem::exists(d.file("out/part_04.stl")));
  EXPECT_TRUE(test::read_file(d.file("out/assembly.json")) == first) << "the same run wrote another assembly.json";
  // A failed run into a new folder creates nothing.
  r = with({"-o", d.file("new"), "--parts", "30", "--time-limit", "1"});
  EXPECT_EQ(r.exit_code, 3);
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(d.path())) entries += e.path().filename() != "t.stl";
  EXPECT_EQ(entries, 1);  // only "out"
}

TEST(Cli, GeometryOptionsAreChecked) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  test::CommandResult r = run_interlock({d.file("t.stl"), "--csg", "magic"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--csg"), std::string::npos) << r.err;
  r = run_interlock({d.file("t.stl"), "--clearance", "-1"});
  EXPECT_EQ(r.exit_code, 1);
  // A 104 mm torus at 16 voxels: h = 6.5 mm; a 4 mm clearance is more than half of it.
  r = run_interlock({d.file("t.stl"), "--resolution", "16", "--parts", "4", "--clearance", "4"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--clearance 4 mm is not below half the voxel size ("), std::string::npos) << r.err;
  // 1 mm is allowed but warned about (over 10% of a voxel).
  r = run_interlock({d.file("t.stl"), "--resolution", "16", "--parts", "4", "--clearance", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the clearance (1 mm) is more than 10% of the voxel size ("), std::string::npos) << r.err;
}

TEST(Cli, NoSolutionExitsWith3AndAHint) {
  test::TempDir d;
  test::write_binary_stl(d.file("t.stl"), test::make_torus(40, 12, 96, 48));
  // A 4 mm build volume holds no voxel of a 5 mm grid.
  test::CommandResult r = run_interlock({d.file("t.stl"), "--resolution", "24", "--build-volume", "4x4x4", "--margin", "0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("build volume is too small"), std::string::npos) << r.err;
  // Fewer parts than cells that lie pairwise too far apart: exit 3 at once, with the count
  // that could. A 200 x 120 x 100 mm bar into 110 mm cubes: the corners of its long face.
  test::write_binary_stl(d.file("bar.stl"), test::make_box({0, 0, 0}, {200, 120, 100}));
  r = run_interlock({d.file("bar.stl"), "--resolution", "12", "--parts", "3", "--build-volume", "110x110x110",
                     "--margin", "0"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("error: 3 parts cannot fit the build volume: 4 voxels of the model lie pairwise too far apart "
                       "for one part to hold two of them; use --parts 4 or more, or a larger build volume"),
            std::string::npos)
      << r.err;
  // A 1 m rod of 10 mm voxels into 25 mm cubes: more cells apart than the automatic count
  // goes to (every other voxel), so it says so instead of searching 45 parts.
  test::write_binary_stl(d.file("rod.stl"), test::make_box({0, 0, 0}, {1000, 20, 20}));
  r = run_interlock({d.file("rod.stl"), "--resolution", "100", "--build-volume", "25x25x25", "--margin", "0", "--json"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("error: the build volume needs more than 45 parts, the automatic count's most: 46 voxels"),
            std::string::npos)
      << r.err;
  // With --json stdout says it too, for a batch that reads only that.
  const auto failed = nlohmann::json::parse(r.out);
  EXPECT_EQ(failed["format"], "interlock-report");
  EXPECT_EQ(failed["input"]["path"], d.file("rod.stl"));
  EXPECT_EQ(failed["error"]["exit_status"], 3);
  EXPECT_EQ("error: " + failed["error"]["message"].get<std::string>() + "\n", r.err.substr(r.err.rfind("error: ")));
  r = run_interlock({d.file("missing.stl"), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(r.out)["error"]["exit_status"], 2) << r.out;
  // 30 parts in a thin ring cannot all be locked: exit 3 with advice, quickly.
  r = run_interlock({d.file("t.stl"), "--resolution", "12", "--parts", "30", "--time-limit", "1"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("fewer parts"), std::string::npos) << r.err;
  // The automatic count over the finer grids: one line, each grid's end, the advice once.
  // At 20 mm the two-voxel margin round has no room on the coarse grid: it used to end the
  // margin rounds with no parts, and the seam stage then read an empty layout (a crash).
  // The message says how far the model is from fitting: the torus's 104 mm over the side.
  for (const auto& [volume, far] : {std::pair{"30x30x30", "up to 3.5 times the build volume's (104 mm against 30 mm)"},
                                    std::pair{"20x20x20", "up to 5.2 times the build volume's (104 mm against 20 mm)"}}) {
    r = run_interlock({d.file("t.stl"), "--build-volume", volume, "--margin", "0", "--time-limit", "1", "-q"});
    EXPECT_NE(r.err.find(std::string("; the model's sides are ") + far + "; try a larger build volume"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.exit_code, 3) << volume << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const char* grid : {"resolution 12: ", "resolution 18: ", "resolution 24: "})
      EXPECT_NE(r.err.find(grid), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("; try "), r.err.rfind("; try ")) << r.err;
    EXPECT_NE(r.err.find("; try a larger build volume"), std::string::npos) << r.err;
  }
  // A 100 mm cube into 55 mm boxes, 8 parts: the rounds without a margin have room and
  // search (and find nothing in 0.01 s); the two-voxel margin round is refused by the
  // check. The error is the search's, not the later refusal's "need more than 9 boxes".
  test::write_binary_stl(d.file("c.stl"), test::make_box({0, 0, 0}, {100, 100, 100}));
  r = run_interlock({d.file("c.stl"), "--parts", "8", "--resolution", "10", "--build-volume", "55x55x55", "--margin", "0",
                     "--time-limit", "0.01", "-q"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("no interlocking layout of 8 parts found"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("need more than"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace interlock
