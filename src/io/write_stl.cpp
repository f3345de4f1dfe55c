// write_stl.cpp — binary STL bytes (x86-64 and every target we build are little-endian).
#include "io/write_stl.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace interlock::io {
namespace {

void put_float(std::string& out, double v) {
  const float f = float(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out.append(b, 4);
}

}  // namespace

std::string binary_stl(const TriMesh& mesh, const std::string& name) {
  std::string out(80, ' ');
  out.replace(0, std::min<size_t>(name.size(), 80), name.substr(0, 80));
  const uint32_t count = uint32_t(mesh.triangles.size());
  char b[4];
  std::memcpy(b, &count, 4);
  out.append(b, 4);
  out.reserve(out.size() + size_t(count) * 50);
  for (const auto& t : mesh.triangles) {
    const Vec3& p = mesh.vertices[size_t(t[0])];
    const Vec3& q = mesh.vertices[size_t(t[1])];
    const Vec3& r = mesh.vertices[size_t(t[2])];
    const Vec3 u = q - p, v = r - p;
    Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (len > 0) n = Vec3{n.x / len, n.y / len, n.z / len};
    for (const Vec3& w : {n, p, q, r}) {
      put_float(out, w.x);
      put_float(out, w.y);
      put_float(out, w.z);
    }
    out.append(2, '\0');
  }
  return out;
}

}  // namespace interlock::io
