// Recursive interlocking extraction on pure voxel shapes: every result verified, seeded.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/extract_parts.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

std::vector<uint8_t> box_domain(std::array<int, 3> dims) { return std::vector<uint8_t>(size_t(dims[0]) * dims[1] * dims[2], 1); }

void expect_extracts(const std::array<int, 3>& dims, const std::vector<uint8_t>& domain, int parts, int group_size,
                     std::array<int, 3> build_volume = {0, 0, 0}) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    ExtractOptions o;
    o.parts = parts;
    o.group_size = group_size;
    o.seed = seed;
    o.build_volume = build_volume;
    auto r = extract_parts(dims, domain, o);
    ASSERT_TRUE(r) << "seed " << seed << ": " << r.error().message;
    const PartLayout& layout = r.value().layout;
    EXPECT_EQ(layout.part_count, parts);
    VerifyOptions v;
    v.group_size = group_size;
    v.build_volume = build_volume;
    const VerifyReport report = verify_interlocking(layout, v);
    EXPECT_TRUE(report.ok) << "seed " << seed << ": " << (report.failures.empty() ? "" : report.failures[0].message);
    // Every domain cell is in a part (the cube is one connected volume).
    for (size_t c = 0; c < domain.size(); ++c) {
      if (domain[c]) {
        EXPECT_GT(layout.labels[c], 0);
      }
    }
  }
}

TEST(ExtractParts, Cube5With6PartsRecursive) { expect_extracts({5, 5, 5}, box_domain({5, 5, 5}), 6, 3); }
TEST(ExtractParts, Cube6With8PartsRecursive) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 8, 3); }
TEST(ExtractParts, Cube6With8PartsGeneral) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 8, 4); }

TEST(ExtractParts, LShape) {
  const std::array<int, 3> dims{6, 6, 3};
  std::vector<uint8_t> domain = box_domain(dims);
  for (int z = 0; z < 3; ++z)
    for (int y = 3; y < 6; ++y)
      for (int x = 3; x < 6; ++x) domain[size_t((z * 6 + y) * 6 + x)] = 0;
  expect_extracts(dims, domain, 4, 3);
}

// No part may span the cube in two directions at once.
TEST(ExtractParts, BuildVolumeIsRespected) { expect_extracts({6, 6, 6}, box_domain({6, 6, 6}), 8, 4, {5, 6, 6}); }

TEST(ExtractParts, SameSeedSameLayout) {
  ExtractOptions o;
  o.parts = 6;
  o.seed = 11;
  auto a = extract_parts({5, 5, 5}, box_domain({5, 5, 5}), o), b = extract_parts({5, 5, 5}, box_domain({5, 5, 5}), o);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a.value().layout.labels, b.value().layout.labels);
  EXPECT_EQ(a.value().layout.directions, b.value().layout.directions);
}

TEST(ExtractParts, TooFewVoxelsIsAnHonestError) {
  ExtractOptions o;
  o.parts = 20;
  auto r = extract_parts({3, 3, 3}, box_domain({3, 3, 3}), o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::NoSolution);
  EXPECT_NE(r.error().message.find("fewer parts"), std::string::npos);
}

}  // namespace
}  // namespace interlock
