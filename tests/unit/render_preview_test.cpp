// The preview rasterizer on constructed cubes: both parts drawn in their own colours,
// shaded (three visible faces, three shades), the background white, the picture centred,
// and PNG bytes with the right header.
#include <gtest/gtest.h>

#include <set>

#include "interlock/render_preview.h"
#include "io/write_png.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh cube(double size) {
  const RawMesh raw = test::make_box({0, 0, 0}, {size, size, size});
  TriMesh m;
  m.vertices = raw.vertices;
  for (const auto& t : raw.triangles) m.triangles.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2])});
  return m;
}

TEST(RenderPreview, TwoCubesInTheirColoursShadedOnWhite) {
  const TriMesh a = cube(10);
  const Image img = render_preview({{&a, {1, 0, 0}, {0, 0, 0}}, {&a, {0, 0, 1}, {30, 0, 0}}}, 300, 200);
  ASSERT_EQ(img.rgb.size(), size_t(300 * 200 * 3));
  std::set<std::array<int, 3>> reds, blues;
  int white = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const std::array<int, 3> c{img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
    if (c == std::array<int, 3>{255, 255, 255}) ++white;
    else if (c[1] == 0 && c[2] == 0) reds.insert(c);
    else if (c[0] == 0 && c[1] == 0) blues.insert(c);
    else ADD_FAILURE() << "a pixel in neither colour: " << c[0] << " " << c[1] << " " << c[2];
  }
  // Three faces of each cube face the camera, each with its own shade.
  EXPECT_EQ(reds.size(), 3u);
  EXPECT_EQ(blues.size(), 3u);
  EXPECT_GT(white, 300 * 200 / 3);
  // The corners are background; the first cube is left of the second.
  EXPECT_EQ(img.rgb[0], 255);
  EXPECT_EQ(img.rgb.back(), 255);
  auto column_of = [&](bool red) {
    double sum = 0, n = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 300; ++x) {
        const size_t i = 3 * size_t(y * 300 + x);
        if (red ? img.rgb[i] > 0 && img.rgb[i + 2] == 0 : img.rgb[i + 2] > 0 && img.rgb[i] == 0) sum += x, ++n;
      }
    return sum / n;
  };
  EXPECT_LT(column_of(true), column_of(false));
  // Same input, same pixels, same PNG bytes; the header gives the size.
  auto png = io::png_bytes(img);
  ASSERT_TRUE(png);
  EXPECT_EQ(png.value(), io::png_bytes(render_preview({{&a, {1, 0, 0}, {0, 0, 0}}, {&a, {0, 0, 1}, {30, 0, 0}}}, 300, 200)).value());
  EXPECT_EQ(png.value().substr(1, 3), "PNG");
  EXPECT_EQ(uint8_t(png.value()[18]), 300 >> 8);
  EXPECT_EQ(uint8_t(png.value()[19]), 300 & 255);
}

}  // namespace
}  // namespace interlock
