// print_orientation.cpp — resting-face areas per direction, then the turn that fits.
#include "interlock/print_orientation.h"

#include <algorithm>
#include <cmath>

namespace interlock {
namespace {

using Matrix = std::array<std::array<int, 3>, 3>;

Vec3 apply(const Matrix& r, const Vec3& p) {
  Vec3 q;
  for (int i = 0; i < 3; ++i) q[i] = r[size_t(i)][0] * p.x + r[size_t(i)][1] * p.y + r[size_t(i)][2] * p.z;
  return q;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[size_t(i)][size_t(j)] += a[size_t(i)][size_t(k)] * b[size_t(k)][size_t(j)];
  return c;
}

/// A rotation taking the unit vector of direction d to -z.
Matrix down_rotation(int d) {
  switch (d) {
    case 0: return {{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}};   // +x -> -z (about y)
    case 1: return {{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};   // -x -> -z
    case 2: return {{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}};   // +y -> -z (about x)
    case 3: return {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}};   // -y -> -z
    case 4: return {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};  // +z -> -z (half turn about x)
    default: return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};   // -z stays
  }
}

}  // namespace

PrintPose orient_for_print(const TriMesh& part, const std::array<double, 3>& build_volume) {
  const Box3 box = bounding_box(part.vertices);
  const double scale = std::max({box.size().x, box.size().y, box.size().z, 1e-9});
  const double tol = 1e-6 * scale;  // "on the extreme plane" (float32 STL coordinates)
  // Area of the faces lying in the part's extreme plane along d and facing d.
  std::array<double, 6> area{};
  // Ties (no flat face: a whole organic model): the projected area of the faces facing d
  // within a first layer of the extreme plane, what the slicer's first layer can hold.
  std::array<double, 6> contact{};
  for (const auto& t : part.triangles) {
    const Vec3 a = part.vertices[size_t(t[0])], b = part.vertices[size_t(t[1])], c = part.vertices[size_t(t[2])];
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    if (!(len > 0)) continue;
    for (int d = 0; d < 6; ++d) {
      const int axis = d >> 1;
      const double s = (d & 1) ? -1 : 1;
      const double plane = (d & 1) ? box.min[axis] : box.max[axis];
      if (s * n[axis] > 0 && std::abs(a[axis] - plane) <= kFirstLayerMm && std::abs(b[axis] - plane) <= kFirstLayerMm &&
          std::abs(c[axis] - plane) <= kFirstLayerMm)
        contact[size_t(d)] += 0.5 * s * n[axis];
      if (s * n[axis] < (1 - 1e-9) * len) continue;  // not facing d
      if (std::abs(a[axis] - plane) <= tol && std::abs(b[axis] - plane) <= tol && std::abs(c[axis] - plane) <= tol)
        area[size_t(d)] += 0.5 * len;
    }
  }
  const Matrix turn = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};  // a quarter turn about z
  const bool limited = build_volume[0] > 0;
  PrintPose best;
  bool have = false;
  double best_height = 0, best_contact = 0;
  for (int d = 0; d < 6; ++d) {
    Matrix r = down_rotation(d);
    for (int q = 0; q < 4; ++q, r = multiply(turn, r)) {
      Vec3 lo = apply(r, box.min), hi = apply(r, box.max);
      for (int a = 0; a < 3; ++a)
        if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
      const Vec3 size = hi - lo;
      const bool fits = !limited || (size.x <= build_volume[0] + 1e-6 && size.y <= build_volume[1] + 1e-6 &&
                                     size.z <= build_volume[2] + 1e-6);
      const bool same_area = std::abs(area[size_t(d)] - best.bed_area_mm2) <= 1e-9 * std::max(1.0, best.bed_area_mm2);
      const bool same_contact = std::abs(contact[size_t(d)] - best_contact) <= 1e-9 * std::max(1.0, best_contact);
      const bool better = !have || (fits && !best.fits) ||
                          (fits == best.fits && (!same_area      ? area[size_t(d)] > best.bed_area_mm2
                                                 : !same_contact ? contact[size_t(d)] > best_contact
                                                                 : size.z < best_height - 1e-9));
      if (!better) continue;
      have = true;
      best.rotation = r;
      best.translation = Vec3{0, 0, 0} - lo;
      best.down = d;
      best.bed_area_mm2 = area[size_t(d)];
      best.fits = fits;
      best_height = size.z;
      best_contact = contact[size_t(d)];
    }
  }
  best.mesh.triangles = part.triangles;  // a rotation keeps the orientation (det +1)
  best.mesh.vertices.reserve(part.vertices.size());
  for (const Vec3& p : part.vertices) best.mesh.vertices.push_back(apply(best.rotation, p) + best.translation);
  return best;
}

PrintPose turned_about_z(const TriMesh& part, const PrintPose& pose, int quarter_turns,
                         const std::array<double, 3>& build_volume) {
  const Matrix turn = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  PrintPose out = pose;
  for (int q = 0; q < quarter_turns; ++q) out.rotation = multiply(turn, out.rotation);
  const Box3 box = bounding_box(part.vertices);
  Vec3 lo = apply(out.rotation, box.min), hi = apply(out.rotation, box.max);
  for (int a = 0; a < 3; ++a)
    if (lo[a] > hi[a]) std::swap(lo[a], hi[a]);
  const Vec3 size = hi - lo;
  out.translation = Vec3{0, 0, 0} - lo;
  out.fits = !(build_volume[0] > 0) || (size.x <= build_volume[0] + 1e-6 && size.y <= build_volume[1] + 1e-6 &&
                                         size.z <= build_volume[2] + 1e-6);
  out.mesh.triangles = part.triangles;
  out.mesh.vertices.clear();
  for (const Vec3& p : part.vertices) out.mesh.vertices.push_back(apply(out.rotation, p) + out.translation);
  return out;
}

}  // namespace interlock
