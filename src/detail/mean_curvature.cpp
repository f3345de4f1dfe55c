#include "detail/mean_curvature.h"

#include <algorithm>
#include <cmath>

namespace interlock::detail {

std::vector<double> mean_curvature(const TriMesh& mesh) {
  const size_t nv = mesh.vertices.size();
  std::vector<Vec3> laplace(nv), normal(nv);
  std::vector<double> area(nv, 0.0);
  for (const auto& t : mesh.triangles) {
    const Vec3 p[3] = {mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])], mesh.vertices[size_t(t[2])]};
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    const double twice_area = norm(n);
    if (twice_area <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      const size_t i = size_t(t[size_t(c)]);
      area[i] += twice_area / 6.0;
      normal[i] = normal[i] + n;
      // The angle at corner c weighs the opposite edge (j, k).
      const int j = (c + 1) % 3, k = (c + 2) % 3;
      const Vec3 u = p[j] - p[c], v = p[k] - p[c];
      const double cot = std::clamp(dot(u, v) / twice_area, -1e3, 1e3);
      const size_t vj = size_t(t[size_t(j)]), vk = size_t(t[size_t(k)]);
      laplace[vj] = laplace[vj] + (p[k] - p[j]) * cot;
      laplace[vk] = laplace[vk] + (p[j] - p[k]) * cot;
    }
  }
  std::vector<double> h(nv, 0.0);
  for (size_t i = 0; i < nv; ++i) {
    if (area[i] <= 0) continue;
    // Sum of (cot a + cot b)(x_j - x_i) is laplace[i]; dividing by 2A gives -2 H n.
    const Vec3 lx = laplace[i] * (1.0 / (2.0 * area[i]));
    const double magnitude = 0.5 * norm(lx);
    h[i] = dot(lx, normal[i]) <= 0 ? magnitude : -magnitude;
  }
  return h;
}

}  // namespace interlock::detail
