// Every reader on files the test writes: counts, welding, transforms, and lying headers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "interlock/load_mesh.h"
#include "io/read_mesh_file.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

using test::TempDir;

RawMesh cube() { return test::make_box({0, 0, 0}, {10, 20, 30}); }

/// The files of ../shared/data/models and ../shared/data/bad that `keep` accepts, sorted
/// (none when ../shared is absent).
template <class Keep>
std::vector<std::string> shared_files(Keep keep) {
  std::vector<std::string> out;
  if (const std::string shared = test::shared_data_dir(); !shared.empty())
    for (const char* dir : {"/models", "/bad"})
      for (const auto& e : std::filesystem::directory_iterator(shared + dir))
        if (keep(e)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_cube(const std::string& path, const char* format) {
  MeshCheck c = check_mesh_file(path, {});
  ASSERT_TRUE(c.mesh) << path << ": " << c.report.verdict;
  EXPECT_EQ(c.report.format, format);
  EXPECT_EQ(c.report.vertices, 8);
  EXPECT_EQ(c.report.triangles, 12);
  EXPECT_NEAR(c.report.volume_mm3, 6000.0, 1e-6);
  EXPECT_NEAR(c.report.bbox_mm.max.z, 30.0, 1e-6);
}

TEST(Readers, AsciiStl) {
  TempDir d;
  test::write_ascii_stl(d.file("c.stl"), cube());
  expect_cube(d.file("c.stl"), "STL");
}

TEST(Readers, BinaryStl) {
  TempDir d;
  test::write_binary_stl(d.file("c.STL"), cube());
  expect_cube(d.file("c.STL"), "STL");
}

TEST(Readers, BinaryStlWhoseHeaderSaysSolid) {
  TempDir d;
  test::write_binary_stl(d.file("c.stl"), cube());
  std::fstream f(d.file("c.stl"), std::ios::in | std::ios::out | std::ios::binary);
  f.write("solid binary", 12);
  f.close();
  expect_cube(d.file("c.stl"), "STL");
}

TEST(Readers, BinaryStlReadsAsOpenMeshReadsIt) {
  // Our binary STL reader replaced OpenMesh's for speed; it must hand load_mesh the same
  // soup: vertices in order of first use, -0 welded to 0, facets whose corners weld
  // together skipped, a repeated facet kept.
  TempDir d;
  std::vector<std::pair<std::string, RawMesh>> cases;
  cases.emplace_back("ball.stl", test::make_icosphere(7.3, 3));
  RawMesh degenerate = cube();
  degenerate.triangles.push_back({0, 0, 1});
  degenerate.triangles.push_back({2, 5, 2});
  cases.emplace_back("degenerate.stl", degenerate);
  RawMesh zeros = cube();  // the origin is a corner; every other facet there says -0
  zeros.vertices.push_back({-0.0, -0.0, 0.0});
  bool flip = false;
  for (auto& t : zeros.triangles)
    for (auto& v : t)
      if (zeros.vertices[size_t(v)] == Vec3{0, 0, 0} && (flip = !flip)) v = int64_t(zeros.vertices.size() - 1);
  cases.emplace_back("zeros.stl", zeros);
  RawMesh twice = cube();
  twice.triangles.push_back(twice.triangles[3]);
  cases.emplace_back("twice.stl", twice);
  RawMesh flat;  // every facet degenerate: no triangles
  flat.vertices = {{0, 0, 0}, {1, 0, 0}};
  flat.triangles = {{0, 0, 1}, {1, 1, 1}};
  cases.emplace_back("flat.stl", flat);
  for (const std::string& f : shared_files([](const std::filesystem::directory_entry& e) {  // and every binary STL
         return e.path().extension() == ".stl" && io::is_binary_stl(e.path().string(), e.file_size());
       }))
    cases.emplace_back(f, RawMesh{});
  for (const auto& [name, mesh] : cases) {
    const bool shared = name.find('/') != std::string::npos;
    const std::string path = shared ? name : d.file(name);
    if (!shared) test::write_binary_stl(path, mesh);
    auto ours = io::read_binary_stl(path, name);
    auto theirs = io::read_with_openmesh(path, name, io::MeshFormat::Stl);
    ASSERT_EQ(bool(ours), bool(theirs)) << name;
    if (!ours) {
      EXPECT_EQ(ours.error().message, theirs.error().message) << name;
      continue;
    }
    EXPECT_GT(ours.value().mesh.triangles.size(), 0u) << name;
    EXPECT_EQ(ours.value().mesh.vertices, theirs.value().mesh.vertices) << name;
    EXPECT_EQ(ours.value().mesh.triangles, theirs.value().mesh.triangles) << name;
  }
}

TEST(Readers, ObjReadsAsOpenMeshReadsIt) {
  // Our OBJ reader replaced OpenMesh's for speed (one pass instead of two through string
  // streams); on every file OpenMesh reads right it must hand load_mesh the same soup:
  // coordinates rounded to float, quads fanned, negative and v/vt/vn corners, repeated
  // corners dropped, a face with fewer than three distinct corners skipped, every other
  // record ignored.
  TempDir d;
  std::vector<std::pair<std::string, std::string>> cases;
  cases.emplace_back("mixed.obj",
                     "# leading comment\r\n"
                     "mtllib none.mtl\r\n"
                     "o thing\ng part\ns 1\nusemtl red\n"
                     "v 0.1 0.2 0.30000000000000004\n"
                     "  v\t1.000000059604645 0 0 1.0\n"
                     "v 0 1 0 0.5 0.5 0.5\n"
                     "v 1 1 0\r\n"
                     "vt 0 0\nvt 1 0 0\nvn 0 0 1\nvp 0.5\n"
                     "f 1/1/1 2/2/1 3/1/1\n"
                     "f 2//1 4//1 3//1 # a comment\n"
                     "f -4 -3 -1 -2\n"
                     "f 1 1 2 3\n"
                     "f 1 2 1\n"
                     "v 0 0 1e-3\n"
                     "f 5 1 2\n"
                     "l 1 2\n"
                     "f +1 2 5\n");
  std::string polygon = "v 0 0 0\n";
  char record[96];
  for (int i = 0; i < 40; ++i) {
    std::snprintf(record, sizeof record, "v %.9f %.9f 0\n", std::cos(i * 0.157), std::sin(i * 0.157));
    polygon += record;
  }
  polygon += "f";
  for (int i = 2; i <= 41; ++i) {
    std::snprintf(record, sizeof record, i % 7 == 0 ? " %d 2" : " %d", i);  // 2 repeated
    polygon += record;
  }
  polygon += "\n";
  cases.emplace_back("polygon.obj", polygon);
  for (const std::string& f : shared_files([](const std::filesystem::directory_entry& e) {  // and every OBJ
         return e.path().extension() == ".obj";
       }))
    cases.emplace_back(f, std::string());
  for (const auto& [name, text] : cases) {
    const bool shared = name.find('/') != std::string::npos;
    const std::string path = shared ? name : d.file(name);
    if (!shared) test::write_text(path, text);
    auto ours = io::read_obj(path, name);
    auto theirs = io::read_with_openmesh(path, name, io::MeshFormat::Obj);
    ASSERT_TRUE(ours) << name << ": " << ours.error().message;
    ASSERT_TRUE(theirs) << name << ": " << theirs.error().message;
    EXPECT_GT(ours.value().mesh.triangles.size(), 0u) << name;
    EXPECT_EQ(ours.value().mesh.vertices, theirs.value().mesh.vertices) << name;
    EXPECT_EQ(ours.value().mesh.triangles, theirs.value().mesh.triangles) << name;
  }
}

TEST(Readers, Obj) {
  TempDir d;
  test::write_obj(d.file("c.obj"), cube());
  expect_cube(d.file("c.obj"), "OBJ");
}

TEST(Readers, ObjQuadsAndNegativeIndicesAndNormals) {
  TempDir d;
  test::write_text(d.file("q.obj"),
                   "# a cube as quads with relative indices\n"
                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                   "vn 0 0 1\n"
                   "f 1//1 3//1 4//1 2//1\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\n"
                   "f -7 -5 -1 -3\n");
  MeshCheck c = check_mesh_file(d.file("q.obj"), {});
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.triangles, 12);
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 1.0);
}

TEST(Readers, Off) {
  TempDir d;
  test::write_off(d.file("c.off"), cube());
  expect_cube(d.file("c.off"), "OFF");
}

TEST(Readers, OffWithCommentsAnywhere) {
  TempDir d;
  test::write_text(d.file("c.off"),
                   "# written by a tool\n\nOFF\n# counts\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                   "# faces\n3 0 2 1\n3 0 1 3 # trailing comment\n3 0 3 2\n3 1 2 3\n");
  MeshCheck c = check_mesh_file(d.file("c.off"), {});
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_NEAR(c.report.volume_mm3, 1.0 / 6.0, 1e-12);
}

TEST(Readers, AsciiPly) {
  TempDir d;
  test::write_ply(d.file("c.ply"), cube(), false);
  expect_cube(d.file("c.ply"), "PLY");
}

TEST(Readers, BinaryPlyWithFacePropertyAfterTheList) {
  TempDir d;
  test::write_ply(d.file("c.ply"), cube(), true);
  expect_cube(d.file("c.ply"), "PLY");
}

// --- glTF: a hand-written file with a node hierarchy -------------------------------------

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

/// The unit cube's buffer: 8 float3 positions then 36 uint16 indices.
std::string cube_buffer() {
  RawMesh m = test::make_box({0, 0, 0}, {1, 1, 1});
  std::string b;
  for (const Vec3& p : m.vertices) {
    const float f[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    b.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  for (const auto& t : m.triangles)
    for (int64_t v : t) {
      const auto i = static_cast<uint16_t>(v);
      b.append(reinterpret_cast<const char*>(&i), 2);
    }
  return b;
}

std::string cube_gltf_json(const std::string& buffer_uri_field, const std::string& nodes) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
         R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{)" + buffer_uri_field + R"("byteLength":168}],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
         R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

// Root scales by 2 and has a child translated by (10, 0, 0) that holds the mesh.
const char* kNodes = R"([{"scale":[2,2,2],"children":[1]},{"translation":[10,0,0],"mesh":0}])";

TEST(Readers, GltfAppliesTheNodeHierarchy) {
  TempDir d;
  const std::string uri = "\"uri\":\"data:application/octet-stream;base64," + base64(cube_buffer()) + "\",";
  test::write_text(d.file("c.gltf"), cube_gltf_json(uri, kNodes));
  MeshCheck c = check_mesh_file(d.file("c.gltf"), {});
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.format, "glTF");
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 8.0);
  EXPECT_DOUBLE_EQ(c.report.bbox_mm.min.x, 20.0);  // 2 * (0 + 10)
  EXPECT_DOUBLE_EQ(c.report.bbox_mm.max.x, 22.0);
}

TEST(Readers, GltfMirroringTransformKeepsTheSolidOutward) {
  TempDir d;
  const std::string uri = "\"uri\":\"data:application/octet-stream;base64," + base64(cube_buffer()) + "\",";
  test::write_text(d.file("m.gltf"), cube_gltf_json(uri, R"([{"scale":[-1,1,1],"mesh":0}])"));
  MeshCheck c = check_mesh_file(d.file("m.gltf"), {});
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.flipped_components, 0) << "the reader must reverse the winding itself";
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 1.0);
  EXPECT_DOUBLE_EQ(c.report.bbox_mm.min.x, -1.0);
}

TEST(Readers, Glb) {
  TempDir d;
  std::string json = cube_gltf_json("", kNodes);
  while (json.size() % 4) json += ' ';
  const std::string bin = cube_buffer();  // 168 bytes, a multiple of 4
  std::string glb = "glTF";
  auto u32 = [&](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<uint32_t>(json.size()));
  u32(0x4E4F534A);  // JSON
  glb += json;
  u32(static_cast<uint32_t>(bin.size()));
  u32(0x004E4942);  // BIN
  glb += bin;
  test::write_text(d.file("c.glb"), glb);
  MeshCheck c = check_mesh_file(d.file("c.glb"), {});
  ASSERT_TRUE(c.mesh) << c.report.verdict;
  EXPECT_EQ(c.report.format, "GLB");
  EXPECT_DOUBLE_EQ(c.report.volume_mm3, 8.0);
}

TEST(Readers, GltfAccessorPastItsBufferIsAnError) {
  TempDir d;
  std::string b = cube_buffer();
  b.resize(100);  // indices cut off
  std::string json = cube_gltf_json("\"uri\":\"data:application/octet-stream;base64," + base64(b) + "\",", kNodes);
  json.replace(json.find("\"byteLength\":168"), 16, "\"byteLength\":100");
  test::write_text(d.file("short.gltf"), json);
  MeshCheck c = check_mesh_file(d.file("short.gltf"), {});
  ASSERT_TRUE(c.error);
  EXPECT_EQ(c.error->code, ErrorCode::InvalidInput);
  EXPECT_EQ(c.error->message.rfind("short.gltf: ", 0), 0u) << c.error->message;
}

// --- files that are not meshes --------------------------------------------------------------

std::string error_of(const std::string& path) {
  MeshCheck c = check_mesh_file(path, {});
  EXPECT_TRUE(c.error) << path;
  if (!c.error) return "";
  EXPECT_EQ(c.error->code, ErrorCode::InvalidInput);
  return c.error->message;
}

TEST(Readers, LyingBinaryStlHeader) {
  TempDir d;
  test::write_binary_stl(d.file("c.stl"), cube());
  std::fstream f(d.file("c.stl"), std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(80);
  const uint32_t huge = 0xFFFFFFFFu;
  f.write(reinterpret_cast<const char*>(&huge), 4);
  f.close();
  EXPECT_EQ(error_of(d.file("c.stl")),
            "c.stl: truncated or malformed binary STL: header declares 4294967295 triangles "
            "(214748364834 bytes), the file has 684 bytes");
}

TEST(Readers, LyingOffHeader) {
  TempDir d;
  test::write_text(d.file("c.off"), "OFF\n1000000000 1 0\n0 0 0\n");
  EXPECT_NE(error_of(d.file("c.off")).find("truncated OFF: header declares 1000000000 vertices"),
            std::string::npos);
}

TEST(Readers, LyingPlyHeader) {
  TempDir d;
  test::write_text(d.file("c.ply"),
                   "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\n"
                   "property float y\nproperty float z\nend_header\n");
  EXPECT_NE(error_of(d.file("c.ply")).find("truncated PLY"), std::string::npos);
}

// Our own PLY reader (ply_reader.cpp): big-endian binary, elements and properties it
// skips (a list among them), quads, and every way the data can run out.
std::string be32(uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  return std::string(b, 4);
}
std::string be_float(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return be32(u);
}

TEST(Readers, BigEndianPlyWithSkippedElementsAndQuads) {
  TempDir d;
  // The 10x20x30 box as 8 vertices (double x, float y, uchar flag, float z) and 6 quads,
  // after an element the reader must skip (a list of ints and a short per record).
  RawMesh box = cube();
  std::string text =
      "ply\nformat binary_big_endian 1.0\ncomment made by the test\nelement camera 2\n"
      "property list uchar int tags\nproperty short id\nelement vertex 8\nproperty double x\n"
      "property float y\nproperty uchar flag\nproperty float z\nelement face 6\n"
      "property uchar kind\nproperty list uchar uint vertex_indices\nend_header\n";
  for (int k = 0; k < 2; ++k) text += std::string(1, char(2)) + be32(7) + be32(9) + std::string("\0\5", 2);
  for (const Vec3& v : box.vertices) {
    double x = v.x;
    uint64_t u;
    std::memcpy(&u, &x, 8);
    text += be32(uint32_t(u >> 32)) + be32(uint32_t(u)) + be_float(float(v.y)) + std::string(1, '\1') + be_float(float(v.z));
  }
  // Pairs of the box's triangles (t, t+1) share an edge: each quad is a, b, c of t and the
  // corner of t+1 that t lacks, in order.
  for (size_t t = 0; t < box.triangles.size(); t += 2) {
    const auto& a = box.triangles[t];
    const auto& b = box.triangles[t + 1];
    int64_t extra = -1;
    for (int64_t v : b)
      if (v != a[0] && v != a[1] && v != a[2]) extra = v;
    text += std::string(1, '\0') + std::string(1, char(4)) + be32(uint32_t(a[0])) + be32(uint32_t(a[1])) +
            be32(uint32_t(a[2])) + be32(uint32_t(extra));
  }
  test::write_text(d.file("be.ply"), text);
  expect_cube(d.file("be.ply"), "PLY");
  // Cut anywhere in the data: one error naming the element, never a crash.
  for (size_t cut : {text.size() - 1, text.size() - 30, text.size() - 150}) {
    test::write_text(d.file("cut.ply"), text.substr(0, cut));
    EXPECT_NE(error_of(d.file("cut.ply")).find("cut.ply: truncated PLY"), std::string::npos) << cut;
  }
}

TEST(Readers, PlyListsAndEmptyElementsAreBounded) {
  TempDir d;
  // A face whose list claims 200 corners in a file that has three.
  test::write_text(d.file("l.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n");
  EXPECT_EQ(error_of(d.file("l.ply")), "l.ply: truncated PLY: the data ends in element 'face' record 1 of 1");
  // A negative list length, and a fractional index.
  test::write_text(d.file("n.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\nproperty list int int vertex_indices\n"
                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n");
  EXPECT_NE(error_of(d.file("n.ply")).find("n.ply: malformed PLY: element 'face' record 1 has a list of length"),
            std::string::npos);
  // An element of 10^18 - 1 records without properties costs nothing; no x, y, z is named.
  test::write_text(d.file("e.ply"), "ply\nformat binary_little_endian 1.0\nelement nothing 999999999999999999\n"
                                    "element vertex 1\nproperty float x\nproperty float y\nend_header\n");
  EXPECT_EQ(error_of(d.file("e.ply")), "e.ply: malformed PLY: the vertex element has no x, y and z");
}

TEST(Readers, EmptyMissingDirectoryUnsupported) {
  TempDir d;
  test::write_text(d.file("e.stl"), "");
  EXPECT_EQ(error_of(d.file("e.stl")), "e.stl: empty file");
  EXPECT_EQ(error_of(d.file("nope.obj")), "nope.obj: cannot open: no such file");
  std::filesystem::create_directory(d.file("dir.stl"));
  EXPECT_EQ(error_of(d.file("dir.stl")), "dir.stl: cannot open: is a directory");
  test::write_text(d.file("x.dae"), "<collada/>");
  EXPECT_NE(error_of(d.file("x.dae")).find("unsupported format '.dae'"), std::string::npos);
}

TEST(Readers, TextWithAMeshExtension) {
  TempDir d;
  test::write_text(d.file("notes.obj"), "this is not a mesh\njust words\n");
  EXPECT_NE(error_of(d.file("notes.obj")).find("notes.obj: "), std::string::npos);
  test::write_text(d.file("notes.stl"), "hello world, not an STL\n");
  EXPECT_NE(error_of(d.file("notes.stl")).find("not an STL file"), std::string::npos);
  test::write_text(d.file("notes.off"), "hello\n");
  EXPECT_NE(error_of(d.file("notes.off")).find("not an OFF file"), std::string::npos);
  test::write_text(d.file("notes.glb"), "hello, not binary glTF at all");
  EXPECT_NE(error_of(d.file("notes.glb")).find("notes.glb: unreadable GLB"), std::string::npos);
}

// Found by fuzz_read_off (build-fuzz/crashes/off-oom-2ded2055...): a vertex line with a
// fourth number shifted OpenMesh's parse until it reserved a 2 GiB face.
TEST(Readers, FuzzOffOomVertexLineWithFourNumbers) {
  TempDir d;
  test::write_text(d.file("four.off"),
                   "OFF\n4 4 0\n0 0 0\n1 0 0 -4.35706\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(error_of(d.file("four.off")), "four.off: malformed OFF: line 4 holds 4 numbers for a vertex (OFF vertices have 3)");
  test::write_text(d.file("count.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n99999999 0 3 2\n3 1 2 3\n");
  EXPECT_NE(error_of(d.file("count.off")).find("count.off: malformed OFF: line 9 is no face"), std::string::npos);
}

// Found by fuzz_read_ply (build-fuzz/crashes/ply-crash-839a73cb...): binary bytes in a
// comment of the header made OpenMesh's PLY reader crash in can_u_read.
TEST(Readers, FuzzPlyCrashBinaryBytesInTheHeader) {
  TempDir d;
  const std::string head = "ply\nformat binary_little_endian 1.0\ncomment gith";
  test::write_text(d.file("b.ply"), head + std::string("\x86\r\x9a)\0\0 A", 8) + "es\nproperty uchar red\nend_header\n\x03");
  EXPECT_EQ(error_of(d.file("b.ply")),
            "b.ply: malformed PLY: binary bytes in the header (byte " + std::to_string(head.size() + 4) + ")");
  test::write_text(d.file("p.ply"), "ply\nformat ascii 1.0\nproperty float x\nelement vertex 0\nend_header\n");
  EXPECT_EQ(error_of(d.file("p.ply")), "p.ply: malformed PLY: a property before any element");
}

// Found by fuzz_read_ply in CI (ply-timeout-879f2b6d...): "end_header" run into the data
// without a newline kept OpenMesh's reader busy forever.
TEST(Readers, FuzzPlyTimeoutEndHeaderWithoutNewline) {
  TempDir d;
  test::write_text(d.file("t.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                                    "property float y\nproperty float z\nend_headerdddddddddddddddd");
  EXPECT_EQ(error_of(d.file("t.ply")), "t.ply: malformed PLY: 'end_header' is not a line of its own");
}

TEST(Readers, ObjDefectsOpenMeshPassedOverAreNamed) {
  TempDir d;
  // A vertex without three numbers: OpenMesh skipped it, shifting every later index.
  test::write_text(d.file("short.obj"), "v 0 0 0\nv 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  EXPECT_EQ(error_of(d.file("short.obj")), "short.obj: malformed OBJ: line 2: a vertex needs three coordinates");
  // Indices past either end, and an index too large for any mesh, stay bad indices (never
  // merged as repeated corners, never wrapped around).
  test::write_text(d.file("far.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\nf 0 0 3\nf 1 2 99999999999999999999\n");
  const MeshCheck far = check_mesh_file(d.file("far.obj"), {});
  ASSERT_TRUE(far.error);
  EXPECT_EQ(far.error->message, "far.obj: out-of-range or negative face indices: 4");
  // A face line of a million corners is read in n log n, not n^2.
  std::string big = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
  for (int i = 0; i < 1000000; ++i) big += (i % 3 == 0 ? " 1" : i % 3 == 1 ? " 2" : " 3");
  test::write_text(d.file("big.obj"), big + "\n");
  auto read = io::read_obj(d.file("big.obj"), "big.obj");
  ASSERT_TRUE(read);
  EXPECT_EQ(read.value().mesh.triangles.size(), 1u);
}

// Found by fuzz_read_obj in CI (obj-crash-21145c63...; minimised: "f /2"): a face corner
// with no vertex index made OpenMesh's OBJ reader assert (!vhandles.empty()) and abort.
TEST(Readers, FuzzObjCrashFaceCornerWithoutVertexIndex) {
  TempDir d;
  test::write_text(d.file("c.obj"), "f /2");
  EXPECT_EQ(error_of(d.file("c.obj")), "c.obj: malformed OBJ: line 1: face corner '/2' has no vertex index");
  test::write_text(d.file("m.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n# f /1\nf 1 2 /3 # x\n");
  EXPECT_EQ(error_of(d.file("m.obj")), "m.obj: malformed OBJ: line 5: face corner '/3' has no vertex index");
  // Corners with texture and normal indices, negative indices and a comment stay valid.
  test::write_text(d.file("ok.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\n"
                                     "f 1/1/1 3//1 2\nf 1 2 4 # side\nf -4 -1 -2\nf 2 3 4\n");
  const MeshCheck ok = check_mesh_file(d.file("ok.obj"), {});
  EXPECT_FALSE(ok.error) << ok.error->message;
  EXPECT_EQ(ok.report.triangles, 4);
}

TEST(Readers, NonFiniteCoordinatesAreNamedInEveryFormat) {
  // The library readers' iostream parsing fails on nan/inf mid-record; the defect must
  // still come out by name, not as garbage indices.
  TempDir d;
  RawMesh m = cube();
  m.vertices[2].y = std::nan("");
  m.vertices[6].z = -INFINITY;
  test::write_obj(d.file("n.obj"), m);
  test::write_off(d.file("n.off"), m);
  test::write_ascii_stl(d.file("n.stl"), m);
  test::write_ply(d.file("n.ply"), m, false);
  test::write_binary_stl(d.file("b.stl"), m);
  test::write_ply(d.file("b.ply"), m, true);
  EXPECT_EQ(error_of(d.file("n.obj")), "n.obj: non-finite coordinates: 2 vertices");
  EXPECT_EQ(error_of(d.file("n.off")), "n.off: non-finite coordinates: 2 vertices");
  EXPECT_EQ(error_of(d.file("n.ply")), "n.ply: non-finite coordinates: 2 vertices");
  // STL stores each vertex once per facet corner, so its count is of corners: only the name.
  EXPECT_NE(error_of(d.file("n.stl")).find("n.stl: non-finite coordinates: "), std::string::npos);
  EXPECT_NE(error_of(d.file("b.stl")).find("b.stl: non-finite coordinates: "), std::string::npos);
  EXPECT_EQ(error_of(d.file("b.ply")), "b.ply: non-finite coordinates: 2 vertices");
}

}  // namespace
}  // namespace interlock
