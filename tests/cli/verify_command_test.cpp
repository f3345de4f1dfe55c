// `interlock verify DIR`: an output folder's assembly.json and parts.3mf checked by the
// exact verifier (split from cli_test.cpp, which had grown past 600 lines).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

#include "interlock/assembly_file.h"
#include "interlock/extract_parts.h"
#include "io/three_mf.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::run_interlock;

// An output folder as the pipeline will write it: assembly.json and one file per part.
AssemblyFile cube_assembly(int group) {
  ExtractOptions o;
  o.parts = 6;
  o.group_size = group;
  auto r = extract_parts({5, 5, 5}, std::vector<uint8_t>(125, 1), o);
  EXPECT_TRUE(r);
  AssemblyFile a;
  a.layout = r.value().layout;
  a.group_size = group;
  a.voxel_size_mm = 10;
  for (int k = 1; k <= 6; ++k) a.part_files.push_back("part_0" + std::to_string(k) + ".stl");
  return a;
}

void write_folder(const std::string& dir, const AssemblyFile& a) {
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/assembly.json", assembly_json(a, {0, 0, 0}));
  for (const std::string& f : a.part_files) test::write_text(dir + "/" + f, "solid\nendsolid\n");
}

TEST(CliVerify, AVerifiedFolderPassesAndRoundTrips) {
  test::TempDir d;
  const AssemblyFile a = cube_assembly(3);
  write_folder(d.file("out"), a);
  auto back = read_assembly(d.file("out"));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back.value().layout.labels, a.layout.labels);
  EXPECT_EQ(back.value().layout.directions, a.layout.directions);
  test::CommandResult r = run_interlock({"verify", d.file("out")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("verified: 6 parts"), std::string::npos) << r.out;
  r = run_interlock({"verify", d.file("out"), "--json"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["verified"], true);
}

TEST(CliVerify, ATamperedLayoutFailsWith3) {
  test::TempDir d;
  AssemblyFile a = cube_assembly(3);
  // The key leaves along its direction only: turn it around and it hits the others.
  a.layout.directions[0] = int8_t(a.layout.directions[0] ^ 1);
  write_folder(d.file("out"), a);
  test::CommandResult r = run_interlock({"verify", d.file("out")});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.err.find("disassembly"), std::string::npos) << r.err;
  // With a build volume the part files themselves are measured: 30 mm cubes fit 40 mm,
  // not 20 mm; a part file that is no solid fails.
  a = cube_assembly(3);
  a.build_volume_mm = {40, 40, 40};
  write_folder(d.file("fits"), a);
  for (const std::string& f : a.part_files) test::write_binary_stl(d.file("fits/" + f), test::make_box({0, 0, 0}, {30, 30, 30}));
  r = run_interlock({"verify", d.file("fits")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  a.build_volume_mm = {20, 20, 20};
  write_folder(d.file("small"), a);
  for (const std::string& f : a.part_files) test::write_binary_stl(d.file("small/" + f), test::make_box({0, 0, 0}, {30, 30, 30}));
  r = run_interlock({"verify", d.file("small")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("build_volume: part_01.stl measures 30 x 30 x 30 mm, more than the build volume (20 x 20 x 20 mm)"),
            std::string::npos)
      << r.err;
  write_folder(d.file("junk_part"), a);  // "solid endsolid": no triangles
  r = run_interlock({"verify", d.file("junk_part")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("part_file: part_01.stl"), std::string::npos) << r.err;
}

// parts.3mf is checked when it is there: six 30 mm cubes on a 40 mm printer, one per
// plate, pass; two on one spot, a missing object, a wrong name, junk each fail.
TEST(CliVerify, PartsThreeMfIsChecked) {
  test::TempDir d;
  AssemblyFile a = cube_assembly(3);
  a.build_volume_mm = {40, 40, 40};
  const RawMesh raw = test::make_box({0, 0, 0}, {30, 30, 30});
  TriMesh cube;
  cube.vertices = raw.vertices;
  for (const auto& t : raw.triangles) cube.triangles.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  auto folder = [&](const std::string& name, std::vector<io::ThreeMfObject> objects) {
    write_folder(d.file(name), a);
    for (const std::string& f : a.part_files) test::write_binary_stl(d.file(name + "/" + f), raw);
    auto bytes = io::three_mf_bytes(objects);
    ASSERT_TRUE(bytes);
    test::write_text(d.file(name + "/parts.3mf"), bytes.value());
  };
  std::vector<io::ThreeMfObject> good;
  for (int k = 1; k <= 6; ++k) good.push_back({"part_0" + std::to_string(k), cube, {60.0 * (k - 1), 0, 0}});
  folder("good", good);
  test::CommandResult r = run_interlock({"verify", d.file("good")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<io::ThreeMfObject> overlap = good;
  overlap[1].translation = {10, 10, 0};
  folder("overlap", overlap);
  r = run_interlock({"verify", d.file("overlap")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("parts_3mf: part_02 overlaps part_01 in parts.3mf"), std::string::npos) << r.err;
  std::vector<io::ThreeMfObject> missing(good.begin(), good.end() - 1);
  folder("missing", missing);
  r = run_interlock({"verify", d.file("missing")});
  EXPECT_NE(r.err.find("parts.3mf holds 5 objects for 6 part files"), std::string::npos) << r.err;
  std::vector<io::ThreeMfObject> renamed = good;
  renamed[2].name = "lid";
  renamed[3].translation.z = 5;
  folder("renamed", renamed);
  r = run_interlock({"verify", d.file("renamed")});
  EXPECT_NE(r.err.find("object 3 is named 'lid', not 'part_03'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("part_04 in parts.3mf does not rest on the plate"), std::string::npos) << r.err;
  folder("junk", good);
  test::write_text(d.file("junk/parts.3mf"), "not a zip");
  r = run_interlock({"verify", d.file("junk")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unreadable 3MF"), std::string::npos) << r.err;
}

TEST(CliVerify, UnreadableFoldersFailWith2) {
  test::TempDir d;
  test::CommandResult r = run_interlock({"verify", d.file("nothing")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("assembly.json"), std::string::npos);
  std::filesystem::create_directories(d.file("junk"));
  test::write_text(d.file("junk/assembly.json"), "{\"format\": \"interlock-assembly\", \"version\": 1, \"grid\": 3}");
  r = run_interlock({"verify", d.file("junk")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("junk/assembly.json"), std::string::npos) << r.err;
  AssemblyFile a = cube_assembly(4);
  write_folder(d.file("gone"), a);
  std::filesystem::remove(d.file("gone/part_03.stl"));
  r = run_interlock({"verify", d.file("gone")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("part_03.stl"), std::string::npos) << r.err;
  EXPECT_EQ(run_interlock({"verify"}).exit_code, 1);
}

}  // namespace
}  // namespace interlock
