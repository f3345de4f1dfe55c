// refine_mesh.cpp — the 1M-triangle input of issue 8: each triangle split into four at its
// edge midpoints, LEVELS times (the surface stays exactly the same, so the model stays a
// valid solid), written as binary STL.
//   interlock_refine_mesh IN OUT.stl LEVELS
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <utility>

#include "interlock/load_mesh.h"
#include "io/write_stl.h"

using namespace interlock;

namespace {

TriMesh split_in_four(const TriMesh& in) {
  TriMesh out;
  out.vertices = in.vertices;
  std::map<std::pair<int32_t, int32_t>, int32_t> mid;
  auto midpoint = [&](int32_t a, int32_t b) {
    const std::pair<int32_t, int32_t> key{std::min(a, b), std::max(a, b)};
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    out.vertices.push_back((in.vertices[size_t(a)] + in.vertices[size_t(b)]) * 0.5);
    const int32_t v = int32_t(out.vertices.size() - 1);
    mid.emplace(key, v);
    return v;
  };
  for (const auto& t : in.triangles) {
    const int32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: interlock_refine_mesh IN OUT.stl LEVELS\n");
    return 1;
  }
  auto loaded = load_mesh(argv[1], LoadOptions{});
  if (!loaded) {
    std::fprintf(stderr, "error: %s\n", loaded.error().message.c_str());
    return 2;
  }
  TriMesh m = std::move(loaded.value().mesh);
  for (int level = std::atoi(argv[3]); level > 0; --level) m = split_in_four(m);
  std::ofstream(argv[2], std::ios::binary) << io::binary_stl(m, "refined");
  std::printf("%s: %zu vertices, %zu triangles\n", argv[2], m.vertices.size(), m.triangles.size());
  return 0;
}
