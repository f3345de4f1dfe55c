// The output writers: SHA-256 against the FIPS 180-4 examples, binary STL read back by our
// own loader, float rounding, the collapse of a degenerate face (the print pose's rescue)
// and the output folder's all-or-nothing rename, also when a SIGTERM comes in the middle.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cgal/surface_ops.h"
#include "detail/sha256.h"
#include "interlock/cut_parts.h"
#include "interlock/load_mesh.h"
#include "interlock/output_folder.h"
#include "io/write_stl.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TEST(Sha256, MatchesTheStandardExamples) {
  EXPECT_EQ(detail::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(detail::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(detail::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(detail::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(BinaryStl, ReadsBackAsTheSameSolid) {
  test::TempDir d;
  const TriMesh box = test::checked_solid(test::make_box({1, 2, 3}, {4, 6, 8}));
  const std::string bytes = io::binary_stl(box, "interlock test");
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_EQ(bytes.substr(0, 14), "interlock test");
  {
    std::ofstream out(d.file("box.stl"), std::ios::binary);
    out << bytes;
  }
  auto back = load_mesh(d.file("box.stl"), LoadOptions{});
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back.value().report.verdict, "ok");
  EXPECT_EQ(back.value().report.vertices, 8);
  EXPECT_DOUBLE_EQ(back.value().report.volume_mm3, 60.0);
}

TEST(RoundToFloat, EveryCoordinateEndsUpFloatExactAndCoincidentVerticesMerge) {
  // GCC 12 -O3 once kept x and y of each vertex at double precision here.
  TriMesh m;
  m.vertices = {{-111.3637111, 83.0556354, 16.95327761}, {-111.3637112, 83.0556355, 16.95327762}, {1, 2, 3}, {4, 5, 6}};
  m.triangles = {{0, 2, 3}, {1, 3, 2}, {0, 1, 2}};
  const TriMesh r = round_to_float(m);
  ASSERT_EQ(r.vertices.size(), 3u);  // vertices 0 and 1 share their float position
  EXPECT_EQ(r.vertices[0].x, -111.36370849609375);
  EXPECT_EQ(r.vertices[0].y, 83.05563354492188);
  EXPECT_EQ(r.vertices[0].z, 16.953277587890625);
  EXPECT_EQ(r.triangles.size(), 2u);  // the face that lost a corner is gone
}

// Rounding a turned part can leave a needle face of zero area (a 1M-triangle Buddha head's
// part 4): here one on a box's edge, closed and consistently oriented. CGAL collapses it
// and the box is whole again.
TEST(RemoveDegenerateFaces, ANeedleOnABoxEdgeCollapsesToTheBox) {
  const RawMesh raw = test::make_box({0, 0, 0}, {10, 20, 30});
  TriMesh m;
  m.vertices = raw.vertices;
  for (const auto& t : raw.triangles) m.triangles.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  ASSERT_EQ(part_mesh_defect(m), "");
  const std::array<int32_t, 3> t = m.triangles[0];
  const int32_t a = t[0], b = t[1], c = t[2];
  const int32_t mid = int32_t(m.vertices.size());
  m.vertices.push_back((m.vertices[size_t(a)] + m.vertices[size_t(b)]) * 0.5);
  m.triangles[0] = {a, mid, c};
  m.triangles.push_back({mid, b, c});
  m.triangles.push_back({a, b, mid});  // the needle: a -> b -> mid -> a, zero area
  ASSERT_EQ(part_mesh_defect(m), "1 degenerate faces");
  auto fixed = cgal::remove_degenerate_faces(m);
  ASSERT_TRUE(fixed) << fixed.error().message;
  EXPECT_EQ(part_mesh_defect(fixed.value()), "");
  EXPECT_NEAR(signed_volume(fixed.value()), 6000.0, 1e-9);
  // The cut's rounding leaves such faces too (Table 1's Buddha head, seeds 20, 21, 23): the
  // settling repairs them there, where they used to send the part to Nef.
  TriMesh settled = m;
  int repairs = 0;
  EXPECT_EQ(settle_rounded_mesh(settled, repairs), "");
  EXPECT_EQ(repairs, 1);
  EXPECT_NEAR(signed_volume(settled), 6000.0, 1e-9);
}

TEST(OutputFolder, ReplacesOnlyWithForceAndLeavesNoTemporary) {
  test::TempDir d;
  const std::string out = d.file("out");
  ASSERT_TRUE(write_output_folder(out, {{"a.txt", "1"}}, false));
  EXPECT_FALSE(write_output_folder(out, {{"a.txt", "2"}}, false));
  ASSERT_TRUE(write_output_folder(out + "/", {{"b.txt", "3"}}, true));
  EXPECT_FALSE(std::filesystem::exists(out + "/a.txt"));
  EXPECT_TRUE(std::filesystem::exists(out + "/b.txt"));
  // Missing parents are made; a file in the way is an error that leaves nothing behind.
  ASSERT_TRUE(write_output_folder(d.file("new/parent/out"), {{"a.txt", "1"}}, false));
  EXPECT_TRUE(std::filesystem::exists(d.file("new/parent/out/a.txt")));
  {
    std::ofstream file(d.file("plain"));
  }
  EXPECT_FALSE(write_output_folder(d.file("plain/out"), {{"a.txt", "1"}}, false));
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(d.path())) {
    const std::string n = e.path().filename().string();
    entries += n != "out" && n != "new" && n != "plain";
  }
  EXPECT_EQ(entries, 0);  // no temporary folder left
}

TEST(OutputFolder, ASignalWhileWritingLeavesTheFinishedFolderAndNoTemporary) {
  // A child writes a folder of many files; once its temporary folder appears it gets a
  // SIGTERM. The signal must take effect only after the rename: the child dies of it (not
  // mid-write), the folder is complete, and no DIR.interlock-tmp-PID is left behind.
  test::TempDir d;
  std::vector<OutputFile> files;
  for (int i = 0; i < 2000; ++i) {
    std::string name = std::to_string(i);  // (not "f" + ...: GCC 12's -Wrestrict false positive)
    name += ".bin";
    files.push_back({name, std::string(16384, char('a' + i % 26))});
  }
  bool caught = false;
  for (int attempt = 0; attempt < 5 && !caught; ++attempt) {
    const std::string out = d.file("out" + std::to_string(attempt));
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const bool ok = bool(write_output_folder(out, files, false));
      _exit(ok ? 0 : 1);
    }
    const std::string tmp = out + ".interlock-tmp-" + std::to_string(pid);
    bool seen = false;
    for (int spin = 0; spin < 20000000 && !seen; ++spin) {
      seen = std::filesystem::exists(tmp);
      int status = 0;
      if (!seen && waitpid(pid, &status, WNOHANG) == pid) break;  // finished before we looked
      if (seen) {
        kill(pid, SIGTERM);
        ASSERT_EQ(waitpid(pid, &status, 0), pid);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended with status " << status;
        EXPECT_EQ(WTERMSIG(status), SIGTERM);
        caught = true;
      }
    }
    if (!seen) continue;
    EXPECT_FALSE(std::filesystem::exists(tmp));
    ASSERT_TRUE(std::filesystem::is_directory(out)) << "the folder was not renamed into place";
    int count = 0;
    for (const auto& e : std::filesystem::directory_iterator(out)) count += e.is_regular_file();
    EXPECT_EQ(count, 2000);
  }
  EXPECT_TRUE(caught) << "the temporary folder was never seen: the writes were too quick to signal in";
}

}  // namespace
}  // namespace interlock
