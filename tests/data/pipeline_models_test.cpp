// End to end on the small shared models at the Table 1 settings, with a build volume that
// forces the split (a cube of 0.95 x the model's longest side, the model scaled to 200 mm):
// the output folder verifies, every STL re-read from disk is a clean closed 2-manifold in
// one piece that fits the build volume, the part volumes add up, and the same seed gives
// the same bytes. The larger models run in scripts/bench.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "interlock/assembly_file.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "interlock/verify_interlocking.h"
#include "io/three_mf.h"

#include <nlohmann/json.hpp>
#include "support/fixtures.h"

namespace interlock {
namespace {

struct EndToEndCase {
  const char* file;
  int resolution;
  int parts;
};

void PrintTo(const EndToEndCase& c, std::ostream* os) { *os << c.file; }

constexpr EndToEndCase kSmallModels[] = {{"duck.obj", 11, 6}, {"max_planck.obj", 11, 10}, {"vase.obj", 12, 6}};

PipelineOptions options_for(const std::string& path, const EndToEndCase& c) {
  PipelineOptions p;
  p.input = path;
  p.load.scale = test::scale_to_longest(path, 200);
  p.grid.resolution = c.resolution;
  p.extraction.parts = c.parts;
  p.build_volume_mm = {190, 190, 190};
  return p;
}

class EndToEnd : public ::testing::TestWithParam<EndToEndCase> {};

TEST_P(EndToEnd, OutputVerifiesAndEveryPartIsACleanFittingSolid) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::TempDir tmp;
  PipelineOptions p = options_for(dir + "/models/" + GetParam().file, GetParam());
  p.output_dir = tmp.file("out");
  auto run = run_pipeline(p);
  ASSERT_TRUE(run) << run.error().message;
  const PipelineResult& r = run.value();

  // The folder: the verifier passes on what was written.
  auto assembly = read_assembly(p.output_dir);
  ASSERT_TRUE(assembly) << assembly.error().message;
  VerifyOptions v;  // the build volume is checked on the part files below
  v.group_size = assembly.value().group_size;
  const VerifyReport verified = verify_interlocking(assembly.value().layout, v);
  ASSERT_TRUE(verified.ok) << verified.failures[0].message;
  ASSERT_EQ(int(assembly.value().part_files.size()), GetParam().parts);

  // Each STL, as a slicer would read it: closed, manifold, no self-intersection, one piece,
  // within the build volume in some axis order.
  double sum = 0;
  for (const std::string& f : assembly.value().part_files) {
    LoadOptions strict;
    strict.repair = false;
    auto part = load_mesh(p.output_dir + "/" + f, strict);
    ASSERT_TRUE(part) << f << ": " << part.error().message;
    EXPECT_EQ(part.value().report.verdict, "ok") << f;
    EXPECT_EQ(part.value().report.components, 1) << f;
    const Vec3 s = part.value().report.bbox_mm.size();
    std::array<double, 3> size{s.x, s.y, s.z};
    std::sort(size.begin(), size.end());
    EXPECT_LE(size[2], 190.0) << f;
    sum += part.value().report.volume_mm3;
    // The print pose: the same solid, turned, on the bed's corner, within x, y, z as given.
    auto print = load_mesh(p.output_dir + "/print/" + f, strict);
    ASSERT_TRUE(print) << "print/" << f << ": " << print.error().message;
    EXPECT_EQ(print.value().report.verdict, "ok") << f;
    EXPECT_NEAR(print.value().report.volume_mm3, part.value().report.volume_mm3, 1e-6 * part.value().report.volume_mm3);
    const Box3 pb = print.value().report.bbox_mm;
    EXPECT_NEAR(pb.min.z, 0, 1e-9) << f;
    EXPECT_NEAR(pb.min.x, 0, 1e-9) << f;
    EXPECT_LE(pb.max.x, 190.0 + 1e-6);
    EXPECT_LE(pb.max.y, 190.0 + 1e-6);
    EXPECT_LE(pb.max.z, 190.0 + 1e-6);
  }
  // parts.3mf: every print pose as an object named like its file, moved onto its plate
  // (inside the plate's bed), the same solid as print/part_NN.stl.
  auto plates = io::read_three_mf(p.output_dir + "/parts.3mf");
  ASSERT_TRUE(plates) << plates.error().message;
  ASSERT_EQ(plates.value().size(), assembly.value().part_files.size());
  for (size_t k = 0; k < plates.value().size(); ++k) {
    const io::ThreeMfObject& o = plates.value()[k];
    const std::string& f = assembly.value().part_files[k];
    EXPECT_EQ(o.name, f.substr(0, f.rfind('.')));
    const TriMesh& pose = r.print_poses[k].mesh;
    ASSERT_EQ(o.mesh.triangles.size(), pose.triangles.size()) << f;
    for (size_t t = 0; t < pose.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        const Vec3 a = o.mesh.vertices[size_t(o.mesh.triangles[t][size_t(c)])];
        const Vec3 b = pose.vertices[size_t(pose.triangles[t][size_t(c)])];
        // lib3mf writes six decimals: one float step at the coordinate's size.
        const double tol = 1e-6 + 1.2e-7 * std::max({std::abs(b.x), std::abs(b.y), std::abs(b.z)});
        ASSERT_LE(std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}), tol) << f << " triangle " << t;
      }
    EXPECT_NEAR(signed_volume(o.mesh), signed_volume(pose), 1e-4 * signed_volume(pose)) << f;
    const PlatePlacement& at = r.plates.parts[k];
    const Box3 b = bounding_box(o.mesh.vertices);
    const Vec3 origin = r.plates.plate_origin(at.plate);
    EXPECT_GE(b.min.x + o.translation.x, origin.x - 1e-3) << f;
    EXPECT_LE(b.max.x + o.translation.x, origin.x + r.plates.bed_x + 1e-3) << f;
    EXPECT_GE(b.min.y + o.translation.y, origin.y - 1e-3) << f;
    EXPECT_LE(b.max.y + o.translation.y, origin.y + r.plates.bed_y + 1e-3) << f;
    EXPECT_NEAR(b.min.z + o.translation.z, 0, 1e-3) << f;
  }
  // assembly.glb: every part, assembled (our glTF reader takes it back as one clean solid
  // of one component per part, in metres), and one animation channel per moving part
  // whose last key is its removal direction times 1.5 model lengths.
  {
    auto glb = check_mesh_file(p.output_dir + "/assembly.glb", LoadOptions{});
    ASSERT_TRUE(glb.mesh) << glb.report.verdict;
    EXPECT_EQ(glb.report.components, GetParam().parts);
    int64_t triangles = 0;
    for (const CutPart& c : r.cut.parts) triangles += int64_t(c.mesh.triangles.size());
    EXPECT_EQ(glb.report.triangles, triangles);
    EXPECT_NEAR(glb.report.volume_mm3 * 1e9, r.cut.parts_volume_mm3, 1e-3 * r.cut.parts_volume_mm3);  // m^3 -> mm^3
    const std::string bytes = test::read_file(p.output_dir + "/assembly.glb");
    uint32_t json_length = 0;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    const auto j = nlohmann::json::parse(bytes.substr(20, json_length));
    ASSERT_EQ(j["animations"].size(), 1u);
    const auto& channels = j["animations"][0]["channels"];
    EXPECT_EQ(channels.size(), size_t(GetParam().parts - 1));  // the base stays
    const Vec3 s = r.input.bbox_mm.size();
    const double longest = std::max({s.x, s.y, s.z});
    for (size_t c = 0; c < channels.size(); ++c) {
      const int node = channels[c]["target"]["node"];
      EXPECT_EQ(j["nodes"][size_t(node)]["name"], "part_0" + std::to_string(c + 1));
      const auto& out = j["accessors"][size_t(j["animations"][0]["samplers"][c]["output"].get<int>())];
      const auto& view = j["bufferViews"][size_t(out["bufferView"].get<int>())];
      const size_t at = 20 + json_length + 8 + view.value("byteOffset", size_t(0)) + 12 * (out["count"].get<size_t>() - 1);
      float last[3];
      std::memcpy(last, bytes.data() + at, 12);
      const int d = r.parts.layout.directions[c];
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(last[a], a == (d >> 1) ? ((d & 1) ? -1.5 : 1.5) * longest : 0.0, 1e-3 * longest) << c;
    }
  }
  // preview.png: a PNG of 960 x 720.
  {
    const std::string png = test::read_file(p.output_dir + "/preview.png");
    ASSERT_GT(png.size(), 33u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    auto be = [&](size_t at) {
      return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
             (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
    };
    EXPECT_EQ(be(16), 960u);
    EXPECT_EQ(be(20), 720u);
  }
  // Volumes: the parts hold the model less the clearance, and the clearance takes no more
  // than a 0.2 mm slab per mating voxel face (plus edge notches: one more face's worth).
  const double model = r.cut.model_volume_mm3, h = r.grid.voxel_size;
  EXPECT_NEAR(sum, r.cut.parts_volume_mm3, 1e-4 * model);
  EXPECT_LT(sum, model);
  EXPECT_LT(model - sum, 2.0 * double(r.mating_faces) * h * h * 0.2) << "clearance loss too large";
  EXPECT_GT(model - sum, 0.25 * double(r.mating_faces) * h * h * 0.2) << "clearance missing";
}

TEST_P(EndToEnd, WithoutClearanceThePartsAddUpToTheModel) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions p = options_for(dir + "/models/" + GetParam().file, GetParam());
  p.solids.clearance_mm = 0;
  auto run = run_pipeline(p);
  ASSERT_TRUE(run) << run.error().message;
  const CutReport& cut = run.value().cut;
  EXPECT_LT(std::abs(cut.model_volume_mm3 - cut.parts_volume_mm3), 1e-4 * cut.model_volume_mm3)
      << cut.model_volume_mm3 << " vs " << cut.parts_volume_mm3;
}

INSTANTIATE_TEST_SUITE_P(SmallModels, EndToEnd, ::testing::ValuesIn(kSmallModels),
                         [](const auto& param_info) {
                           std::string n = param_info.param.file;
                           std::replace(n.begin(), n.end(), '.', '_');
                           return n;
                         });

TEST(EndToEndDeterminism, SameSeedGivesByteIdenticalFolders) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  test::TempDir tmp;
  PipelineOptions p = options_for(dir + "/models/duck.obj", kSmallModels[0]);
  for (const char* out : {"a", "b"}) {
    p.output_dir = tmp.file(out);
    auto run = run_pipeline(p);
    ASSERT_TRUE(run) << run.error().message;
  }
  std::vector<std::string> names;
  const auto files_in = [&](const std::string& root) {
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root))
      if (e.is_regular_file()) found.push_back(std::filesystem::relative(e.path(), root).string());
    std::sort(found.begin(), found.end());
    return found;
  };
  names = files_in(tmp.file("a"));
  ASSERT_EQ(names.size(), 16u);  // six parts, six in print pose, parts.3mf, assembly.glb/json, preview.png
  EXPECT_EQ(files_in(tmp.file("b")), names);
  for (const std::string& n : names)
    EXPECT_TRUE(test::read_file(tmp.file("a/" + n)) == test::read_file(tmp.file("b/" + n))) << n << " differs";
}

// Table 1's rabbit (200 mm, grid 16, 16 parts in 89 mm), seed 7: the parts found cut one
// part into its piece and a crumb of 0.75 mm^3 (0.0004 voxel volumes), a bump of the
// surface between the sample points. The crumb is dropped and reported; the parts are not
// made again (under a 1e-5 voxel threshold they were: seed 6, which showed it until the
// voxels in a leftover's way could move, then found none).
TEST(EndToEndCrumbs, ACrumbTheSamplingCannotSeeIsDroppedNotAReasonToMakeThePartsAgain) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent";
  PipelineOptions p;
  p.input = dir + "/models/rabbit.off";
  p.load.scale = test::scale_to_longest(p.input, 200);
  p.grid.resolution = 16;
  p.grid.seed = 7;
  p.extraction.parts = 16;
  p.build_volume_mm = {89, 89, 89};
  auto run = run_pipeline(p);
  ASSERT_TRUE(run) << run.error().message;
  const PipelineResult& r = run.value();
  for (const std::string& w : r.warnings) EXPECT_EQ(w.find("made other parts"), std::string::npos) << w;
  const double voxel = r.grid.voxel_size * r.grid.voxel_size * r.grid.voxel_size;
  ASSERT_GE(r.cut.slivers, 1);
  EXPECT_GT(r.cut.sliver_volume_mm3, 1e-5 * voxel) << "no crumb the old threshold kept: another seed";
  EXPECT_LT(r.cut.sliver_volume_mm3, r.cut.slivers * kCrumbVoxels * voxel);
  EXPECT_TRUE(r.verification.ok);
  ASSERT_EQ(int(r.cut.parts.size()), 16);
}

}  // namespace
}  // namespace interlock
