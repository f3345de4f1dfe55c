#include "interlock/mesh.h"

#include <algorithm>

namespace interlock {

Box3 bounding_box(const std::vector<Vec3>& points) {
  Box3 box;
  if (points.empty()) return box;
  box.min = box.max = points.front();
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], p[a]);
      box.max[a] = std::max(box.max[a], p[a]);
    }
  return box;
}

void renumber_by_first_use(TriMesh& mesh) {
  std::vector<int32_t> index(mesh.vertices.size(), -1);
  std::vector<Vec3> vertices;
  vertices.reserve(mesh.vertices.size());
  for (auto& t : mesh.triangles)
    for (int32_t& v : t) {
      if (index[size_t(v)] < 0) {
        index[size_t(v)] = int32_t(vertices.size());
        vertices.push_back(mesh.vertices[size_t(v)]);
      }
      v = index[size_t(v)];
    }
  mesh.vertices = std::move(vertices);
}

double surface_area(const TriMesh& mesh) {
  double twice = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[static_cast<size_t>(t[0])];
    twice += norm(cross(mesh.vertices[static_cast<size_t>(t[1])] - a, mesh.vertices[static_cast<size_t>(t[2])] - a));
  }
  return twice / 2.0;
}

double signed_volume(const TriMesh& mesh) {
  // Relative to the first vertex to keep the sum well conditioned far from the origin.
  if (mesh.vertices.empty()) return 0;
  const Vec3 o = mesh.vertices.front();
  double six_v = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[static_cast<size_t>(t[0])] - o;
    const Vec3 b = mesh.vertices[static_cast<size_t>(t[1])] - o;
    const Vec3 c = mesh.vertices[static_cast<size_t>(t[2])] - o;
    six_v += dot(a, cross(b, c));
  }
  return six_v / 6.0;
}

}  // namespace interlock
