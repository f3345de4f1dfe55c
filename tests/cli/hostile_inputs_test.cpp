// Issue 10's hostile inputs through the real command line: each one generated here, each
// must end with its documented exit status and exactly one stderr line naming the file
// and the defect, and must leave no output folder. The table this test checks is the one
// in the README ("Hostile inputs"); `--gtest_filter=HostileInputs.*` prints it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "support/fixtures.h"

namespace interlock {
namespace {

struct Case {
  const char* name;      // what the input is
  std::string file;      // its name in the temp folder
  std::function<void(const std::string&)> make;
  std::vector<std::string> args;  // after the path
  int exit_code;
  const char* message;   // a substring of the one stderr line
};

RawMesh cube(double s = 10) { return test::make_box({0, 0, 0}, {s, s, s}); }

std::string binary_stl_bytes(const RawMesh& m) {
  test::TempDir d;
  test::write_binary_stl(d.file("x.stl"), m);
  return test::read_file(d.file("x.stl"));
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = char(rng() & 0xFF);
  return s;
}

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"empty file", "empty.stl", [](const std::string& p) { write_bytes(p, ""); }, {}, 2, "empty.stl: empty file"});
  c.push_back({"text with a mesh extension", "notes.stl",
               [](const std::string& p) { test::write_text(p, "hello world, not an STL\n"); }, {}, 2,
               "notes.stl: not an STL file"});
  for (const char* ext : {"stl", "obj", "off", "ply", "glb"}) {
    c.push_back({"random bytes", std::string("random.") + ext,
                 [](const std::string& p) { write_bytes(p, random_bytes(4096, 7)); }, {}, 2, "random."});
  }
  c.push_back({"truncated binary STL", "truncated.stl",
               [](const std::string& p) {
                 const std::string b = binary_stl_bytes(cube());
                 write_bytes(p, b.substr(0, b.size() - 30));
               },
               {}, 2, "truncated.stl: "});
  c.push_back({"binary STL declaring 4 billion triangles", "huge.stl",
               [](const std::string& p) {
                 std::string b = binary_stl_bytes(cube());
                 b[80] = b[81] = b[82] = b[83] = char(0xFF);
                 write_bytes(p, b);
               },
               {}, 2, "huge.stl: "});
  c.push_back({"OBJ with NaN coordinates", "nan.obj",
               [](const std::string& p) {
                 RawMesh m = cube();
                 m.vertices[3].x = std::nan("");
                 test::write_obj(p, m);
               },
               {}, 2, "nan.obj: non-finite coordinates: 1 vertex"});
  c.push_back({"OFF with infinite coordinates", "inf.off",
               [](const std::string& p) {
                 RawMesh m = cube();
                 m.vertices[5].z = INFINITY;
                 test::write_off(p, m);
               },
               {}, 2, "inf.off: non-finite coordinates: 1 vertex"});
  c.push_back({"OBJ with a negative index past the start", "negative.obj",
               [](const std::string& p) {
                 test::write_text(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf -9 4 3\nf 2 3 4\n");
               },
               {}, 2, "negative.obj: "});
  c.push_back({"OFF with an index out of range", "range.off",
               [](const std::string& p) {
                 test::write_text(p, "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 7\n3 1 2 3\n");
               },
               {}, 2, "range.off: "});
  c.push_back({"OFF header claiming more vertices than the file has", "lying.off",
               [](const std::string& p) { test::write_text(p, "OFF\n100000 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n"); },
               {}, 2, "lying.off: "});
  c.push_back({"a directory named like a mesh", "folder.stl",
               [](const std::string& p) { std::filesystem::create_directory(p); }, {}, 2,
               "folder.stl: cannot open: is a directory"});
  c.push_back({"a model scaled to 1e-9", "tiny.stl", [](const std::string& p) { test::write_binary_stl(p, cube(1)); },
               {"--scale", "1e-9"}, 2, "tiny.stl: the model is 1e-09 mm across"});
  c.push_back({"a model scaled to 1e9", "vast.stl", [](const std::string& p) { test::write_binary_stl(p, cube(1)); },
               {"--scale", "1e9"}, 2, "vast.stl: the model is 1e+09 mm across"});
  c.push_back({"a flat (zero-volume) mesh", "flat.obj",
               [](const std::string& p) { test::write_obj(p, test::make_box({0, 0, 0}, {10, 10, 0})); }, {}, 2,
               "flat.obj: "});
  c.push_back({"two coincident copies of a solid", "twice.stl",
               [](const std::string& p) { test::write_binary_stl(p, test::append(cube(), cube())); }, {}, 2,
               "twice.stl: non-manifold edges"});
  c.push_back({"two overlapping copies of a solid", "overlap.obj",
               [](const std::string& p) {
                 test::write_obj(p, test::append(cube(), test::translated(cube(), {3, 4, 5})));
               },
               {}, 2, "overlap.obj: self-intersections"});
  c.push_back({"two separate solids", "apart.stl",
               [](const std::string& p) {
                 test::write_binary_stl(p, test::append(cube(), test::translated(cube(5), {20, 0, 0})));
               },
               {}, 2, "apart.stl: the model is 2 separate solids (10 x 10 x 10 mm and 5 x 5 x 5 mm)"});
  return c;
}

TEST(HostileInputs, EachGivesItsExitCodeAndOneLineNamingTheDefect) {
  test::TempDir d;
  std::printf("| input | exit | message |\n|---|---|---|\n");
  std::fflush(stdout);  // (the command runs in a forked child: nothing may wait in the buffer)
  for (const Case& k : cases()) {
    const std::string path = d.file(k.file);
    k.make(path);
    std::vector<std::string> args{path, "--parts", "2", "-o", d.file("out")};
    args.insert(args.end(), k.args.begin(), k.args.end());
    const test::CommandResult r = test::run_interlock(args);
    std::string line = r.err;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    for (size_t at; (at = line.find(d.path() + "/")) != std::string::npos;) line.erase(at, d.path().size() + 1);
    std::printf("| %s | %d | `%s` |\n", k.name, r.exit_code, line.c_str());
    std::fflush(stdout);
    EXPECT_EQ(r.exit_code, k.exit_code) << k.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << k.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << k.name << ": " << r.err;
    EXPECT_NE(r.err.find(k.message), std::string::npos) << k.name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(d.file("out"))) << k.name;
  }
}

// Root reads every file whatever its mode: the case only means something for other users.
TEST(HostileInputs, AnUnreadableFileIsNamed) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop reading";
  test::TempDir d;
  test::write_binary_stl(d.file("locked.stl"), cube());
  std::filesystem::permissions(d.file("locked.stl"), std::filesystem::perms::none);
  const test::CommandResult r = test::run_interlock({d.file("locked.stl")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("locked.stl: cannot open"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace interlock
