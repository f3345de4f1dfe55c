// Plates for parts.3mf: exact counts on constructed footprints, and on random ones every
// part inside its plate's bed, none overlapping another (with the gap); and the 3MF file
// read back through lib3mf: names, meshes and translations as written, bytes repeatable;
// coordinates and translations rounded for 3MF survive bit for bit, others are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "interlock/arrange_plates.h"
#include "interlock/random.h"
#include "io/three_mf.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

Box3 box(double x, double y, double z) { return {{0, 0, 0}, {x, y, z}}; }

/// Every placed footprint inside its plate and apart from the others by the gap.
void expect_valid(const std::vector<Box3>& boxes, const PlateLayout& layout) {
  ASSERT_EQ(layout.parts.size(), boxes.size());
  std::vector<Box3> placed;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const PlatePlacement& p = layout.parts[i];
    ASSERT_GE(p.plate, 0);
    ASSERT_LT(p.plate, layout.plates);
    const Vec3 lo = boxes[i].min + p.offset, hi = boxes[i].max + p.offset;
    const Vec3 origin = layout.plate_origin(p.plate);
    EXPECT_GE(lo.x, origin.x - 1e-9);
    EXPECT_LE(hi.x, origin.x + layout.bed_x + 1e-9);
    EXPECT_GE(lo.y, origin.y - 1e-9);
    EXPECT_LE(hi.y, origin.y + layout.bed_y + 1e-9);
    EXPECT_NEAR(lo.z, 0, 1e-12);
    placed.push_back({lo, hi});
  }
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 1; j < placed.size(); ++j) {
      const bool apart = placed[i].max.x + kPlateGapMm <= placed[j].min.x + 1e-9 ||
                         placed[j].max.x + kPlateGapMm <= placed[i].min.x + 1e-9 ||
                         placed[i].max.y + kPlateGapMm <= placed[j].min.y + 1e-9 ||
                         placed[j].max.y + kPlateGapMm <= placed[i].min.y + 1e-9;
      EXPECT_TRUE(apart) << i << " and " << j;
    }
}

TEST(ArrangePlates, ExactCountsOnConstructedFootprints) {
  // Nine 50 mm squares fit a 170 mm bed (3 x 3 with 6 mm gaps: 162 mm); the tenth opens a
  // second plate.
  std::vector<Box3> small(10, box(50, 50, 20));
  PlateLayout a = arrange_plates(small, {170, 170, 170});
  EXPECT_EQ(a.plates, 2);
  expect_valid(small, a);
  int on_first = 0;
  for (const PlatePlacement& p : a.parts) on_first += p.plate == 0;
  EXPECT_EQ(on_first, 9);
  // 100 mm squares: one per 170 mm plate (100 + 6 + 100 > 170), plates 190 mm apart.
  std::vector<Box3> big(4, box(100, 100, 80));
  PlateLayout b = arrange_plates(big, {170, 170, 170});
  EXPECT_EQ(b.plates, 4);
  EXPECT_DOUBLE_EQ(b.pitch_x, 170 + kPlateSpacingMm);
  expect_valid(big, b);
  // Four plates: two rows of two.
  EXPECT_EQ(b.columns, 2);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(b.parts[size_t(k)].offset.x, (k % 2) * b.pitch_x);
    EXPECT_DOUBLE_EQ(b.parts[size_t(k)].offset.y, (k / 2) * b.pitch_y);
  }
  // 26 plates (pumpkin's 27 parts at 300 mm into the MINI): 6 columns, 5 rows; every part
  // within 1.2 m of the origin, where a row of 26 plates reached 4.9 m and PrusaSlicer 2.5
  // sliced nothing past 2.1 m.
  std::vector<Box3> many(26, box(150, 150, 100));
  PlateLayout m = arrange_plates(many, {170, 170, 170});
  EXPECT_EQ(m.plates, 26);
  EXPECT_EQ(m.columns, 6);
  expect_valid(many, m);
  double far = 0;
  for (size_t k = 0; k < many.size(); ++k) {
    const Vec3 hi = many[k].max + m.parts[k].offset;
    far = std::max({far, hi.x, hi.y});
  }
  EXPECT_DOUBLE_EQ(far, 5 * 190.0 + 150);
  // Boxes not at the origin are moved by their minimum corner.
  std::vector<Box3> shifted{{{10, 20, 5}, {40, 50, 25}}};
  PlateLayout c = arrange_plates(shifted, {170, 170, 170});
  EXPECT_EQ(c.parts[0].offset.x, -10);
  EXPECT_EQ(c.parts[0].offset.y, -20);
  EXPECT_EQ(c.parts[0].offset.z, -5);
}

TEST(ArrangePlates, RandomFootprintsStayOnTheirPlatesApart) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Box3> boxes;
    const int n = 1 + int(rng.below(20));
    for (int i = 0; i < n; ++i) boxes.push_back(box(rng.uniform(5, 170), rng.uniform(5, 170), rng.uniform(5, 170)));
    const bool no_bed = trial % 4 == 0;
    PlateLayout layout = arrange_plates(boxes, no_bed ? std::array<double, 3>{0, 0, 0} : std::array<double, 3>{170, 170, 170});
    expect_valid(boxes, layout);
    if (no_bed) {
      EXPECT_EQ(layout.plates, 1);
    }
    EXPECT_LE(layout.plates, n);
  }
}

TEST(ThreeMf, WrittenObjectsReadBackExactlyAndTheBytesRepeat) {
  test::TempDir d;
  const RawMesh a = test::make_box({0, 0, 0}, {10, 20, 30});
  TriMesh m;
  m.vertices = a.vertices;
  for (const auto& t : a.triangles) m.triangles.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  std::vector<io::ThreeMfObject> objects{{"part_01", m, {0, 0, 0}}, {"part_02", m, {16, 0, 0}}};
  auto bytes = io::three_mf_bytes(objects);
  ASSERT_TRUE(bytes) << bytes.error().message;
  auto again = io::three_mf_bytes(objects);
  ASSERT_TRUE(again);
  EXPECT_EQ(bytes.value(), again.value());  // no random UUIDs, no timestamps
  {
    std::ofstream out(d.file("p.3mf"), std::ios::binary);
    out << bytes.value();
  }
  auto read = io::read_three_mf(d.file("p.3mf"));
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read.value().size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const io::ThreeMfObject& o = read.value()[i];
    EXPECT_EQ(o.name, objects[i].name);
    EXPECT_EQ(o.translation.x, objects[i].translation.x);
    // The same triangles, corner by corner (the file numbers vertices by first use).
    ASSERT_EQ(o.mesh.vertices.size(), m.vertices.size());
    ASSERT_EQ(o.mesh.triangles.size(), m.triangles.size());
    for (size_t k = 0; k < m.triangles.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        const Vec3 p = o.mesh.vertices[size_t(o.mesh.triangles[k][size_t(c)])];
        const Vec3 q = m.vertices[size_t(m.triangles[k][size_t(c)])];
        EXPECT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z) << k << " " << c;
      }
  }
  std::ofstream(d.file("junk.3mf")) << "not a zip";
  auto junk = io::read_three_mf(d.file("junk.3mf"));
  ASSERT_FALSE(junk);
  EXPECT_NE(junk.error().message.find("unreadable 3MF"), std::string::npos);
}

// lib3mf 1.8 truncates f * 1e6f when it writes a coordinate, so not every float comes back:
// 4.14077282f is written as 4.140772 and read as 4.14077187f (seen on a duck part). Values
// from three_mf_coordinate, at every scale a print pose has, do come back, bit for bit.
TEST(ThreeMf, RoundedCoordinatesSurviveAndOthersAreRefused) {
  Rng rng(8);
  TriMesh m;
  size_t moved = 0;
  double worst = 0;
  for (int i = 0; i < 30000; ++i) {
    const double magnitude = std::pow(10.0, rng.uniform(-4, std::log10(400.0)));
    const double x = rng.below(8) == 0 ? -magnitude : magnitude;
    const float q = io::three_mf_coordinate(x);
    ASSERT_EQ(io::three_mf_coordinate(q), q) << x;  // a rounded value stays
    // Near the text's grid step at |x| (1e-6 below 16.7 mm, the float product's above).
    const double step = std::max(1e-6, std::abs(x) * 2.5e-7);
    worst = std::max(worst, std::abs(double(q) - x) / step);
    moved += double(q) != double(float(x));
    m.vertices.push_back({q, double(io::three_mf_coordinate(x * 0.5)), double(io::three_mf_coordinate(x + 7))});
    if (i >= 2) m.triangles.push_back({int32_t(i - 2), int32_t(i - 1), int32_t(i)});
  }
  std::printf("worst move %.3f grid steps\n", worst);
  EXPECT_LE(worst, 8);
  EXPECT_GT(moved, 1000u);  // the rounding is not float32's
  auto bytes = io::three_mf_bytes({{"part_01", m, {0, 0, 0}}});
  ASSERT_TRUE(bytes) << bytes.error().message;
  auto back = io::read_three_mf_bytes(bytes.value(), "p.3mf");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back.value().size(), 1u);
  ASSERT_EQ(back.value()[0].mesh.vertices.size(), m.vertices.size());
  for (size_t k = 0; k < m.vertices.size(); ++k)
    for (int a = 0; a < 3; ++a) ASSERT_EQ(float(back.value()[0].mesh.vertices[k][a]), float(m.vertices[k][a])) << k;

  TriMesh raw = m;
  raw.vertices[1].x = double(4.14077282f);
  auto refused = io::three_mf_bytes({{"part_01", raw, {0, 0, 0}}});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("vertex 1 of 'part_01' reads back as 4.14077187"), std::string::npos)
      << refused.error().message;

  // Translations keep six significant digits (a ball's 45 parts reach 1052.986 mm).
  EXPECT_EQ(io::three_mf_translation(1052.986), 1052.99f);
  EXPECT_EQ(io::three_mf_translation(double(io::three_mf_translation(1052.986))), 1052.99f);
  EXPECT_EQ(io::three_mf_translation(190), 190.0f);
  EXPECT_FALSE(io::three_mf_bytes({{"part_01", m, {1052.986, 0, 0}}}));
  EXPECT_TRUE(io::three_mf_bytes({{"part_01", m, {io::three_mf_translation(1052.986), 0, 0}}}));
}

}  // namespace
}  // namespace interlock
