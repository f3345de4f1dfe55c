// render_preview.cpp — orthographic z-buffer rasterizer with flat shading.
#include "interlock/render_preview.h"

#include <algorithm>
#include <cmath>

namespace interlock {
namespace {

Vec3 normalized(Vec3 v) {
  const double l = norm(v);
  return l > 0 ? v * (1 / l) : v;
}

}  // namespace

std::array<float, 3> part_colour(int k) {
  static const std::array<float, 3> palette[12] = {
      {0.90f, 0.30f, 0.24f}, {0.20f, 0.53f, 0.86f}, {0.96f, 0.70f, 0.15f}, {0.30f, 0.70f, 0.35f},
      {0.60f, 0.40f, 0.80f}, {0.10f, 0.75f, 0.75f}, {0.95f, 0.50f, 0.65f}, {0.55f, 0.45f, 0.30f},
      {0.60f, 0.80f, 0.20f}, {0.35f, 0.35f, 0.55f}, {0.95f, 0.55f, 0.35f}, {0.50f, 0.65f, 0.70f}};
  return palette[size_t(((k - 1) % 12 + 12) % 12)];
}

Image render_preview(const std::vector<PreviewPart>& parts, int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgb.assign(size_t(width) * size_t(height) * 3, 255);
  // The camera looks from the front-right-above; z is up in the image.
  const Vec3 view = normalized({1.0, -1.6, 1.1});  // towards the camera
  const Vec3 right = normalized(cross(Vec3{-view.x, -view.y, -view.z}, Vec3{0, 0, 1}));
  const Vec3 up = cross(right, Vec3{-view.x, -view.y, -view.z});
  const Vec3 light = normalized({0.5, -0.8, 1.3});
  // Fit every projected vertex in, 6% margin, square pixels.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PreviewPart& p : parts)
    for (const Vec3& v : p.mesh->vertices) {
      const Vec3 q = v + p.offset;
      x0 = std::min(x0, dot(q, right));
      x1 = std::max(x1, dot(q, right));
      y0 = std::min(y0, dot(q, up));
      y1 = std::max(y1, dot(q, up));
    }
  if (!(x1 > x0) || !(y1 > y0)) return img;
  const double scale = 0.88 * std::min(width / (x1 - x0), height / (y1 - y0));
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  std::vector<double> depth(size_t(width) * size_t(height), -1e300);
  for (const PreviewPart& p : parts)
    for (const auto& t : p.mesh->triangles) {
      const Vec3 a = p.mesh->vertices[size_t(t[0])] + p.offset, b = p.mesh->vertices[size_t(t[1])] + p.offset,
                 c = p.mesh->vertices[size_t(t[2])] + p.offset;
      const Vec3 n = normalized(cross(b - a, c - a));
      if (dot(n, view) <= 0) continue;  // facing away
      const double shade = 0.35 + 0.65 * std::max(0.0, dot(n, light));
      uint8_t colour[3];
      for (int k = 0; k < 3; ++k) colour[k] = uint8_t(std::lround(255 * std::min(1.0, p.rgb[size_t(k)] * shade)));
      double sx[3], sy[3], sz[3];
      const Vec3* corners[3] = {&a, &b, &c};
      for (int k = 0; k < 3; ++k) {
        sx[k] = 0.5 * width + (dot(*corners[k], right) - cx) * scale;
        sy[k] = 0.5 * height - (dot(*corners[k], up) - cy) * scale;
        sz[k] = dot(*corners[k], view);
      }
      const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (std::abs(area) < 1e-12) continue;
      const int ix0 = std::max(0, int(std::floor(std::min({sx[0], sx[1], sx[2]})))),
                ix1 = std::min(width - 1, int(std::ceil(std::max({sx[0], sx[1], sx[2]})))),
                iy0 = std::max(0, int(std::floor(std::min({sy[0], sy[1], sy[2]})))),
                iy1 = std::min(height - 1, int(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
      for (int y = iy0; y <= iy1; ++y)
        for (int x = ix0; x <= ix1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          const double w0 = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
          const double w1 = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
          const double w2 = 1 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const double z = w0 * sz[0] + w1 * sz[1] + w2 * sz[2];
          const size_t at = size_t(y) * size_t(width) + size_t(x);
          if (z <= depth[at]) continue;
          depth[at] = z;
          std::copy(colour, colour + 3, img.rgb.begin() + std::ptrdiff_t(3 * at));
        }
    }
  return img;
}

}  // namespace interlock
