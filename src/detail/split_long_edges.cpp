// split_long_edges.cpp — a max-heap of long edges over an edge -> faces map.
#include "detail/split_long_edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <utility>

namespace interlock::detail {
namespace {

uint64_t edge_key(int32_t a, int32_t b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

/// The faces on an edge: -1 for none yet, -2 once a third face was seen (not manifold).
struct EdgeFaces {
  int32_t f[2] = {-1, -1};
  void add(int32_t face) {
    if (f[0] == -1) f[0] = face;
    else if (f[1] == -1) f[1] = face;
    else f[0] = f[1] = -2;
  }
  void replace(int32_t from, int32_t to) {
    if (f[0] == from) f[0] = to;
    else if (f[1] == from) f[1] = to;
  }
  bool manifold() const { return f[0] >= 0 && f[1] >= 0; }
};

/// Rotates t so that it reads (a, b, c): the directed edge a -> b first. False when the
/// face has no such directed edge.
bool starting_with(std::array<int32_t, 3>& t, int32_t a, int32_t b) {
  for (int i = 0; i < 3; ++i)
    if (t[size_t(i)] == a && t[size_t((i + 1) % 3)] == b) {
      t = {t[size_t(i)], t[size_t((i + 1) % 3)], t[size_t((i + 2) % 3)]};
      return true;
    }
  return false;
}

}  // namespace

SplitStats split_long_edges(TriMesh& mesh, const std::vector<int32_t>& faces, double max_length) {
  SplitStats stats;
  const double limit2 = max_length * max_length;
  std::vector<uint8_t> selected(mesh.triangles.size(), 0);
  for (int32_t f : faces)
    if (f >= 0 && size_t(f) < selected.size()) selected[size_t(f)] = 1;
  std::unordered_map<uint64_t, EdgeFaces> edges;
  edges.reserve(mesh.triangles.size() * 3 / 2 + 16);
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int e = 0; e < 3; ++e)
      edges[edge_key(mesh.triangles[f][size_t(e)], mesh.triangles[f][size_t((e + 1) % 3)])].add(int32_t(f));
  auto length2 = [&](int32_t a, int32_t b) {
    const Vec3 d = mesh.vertices[size_t(a)] - mesh.vertices[size_t(b)];
    return dot(d, d);
  };
  // Longest first; equal lengths by key, so the order depends on the mesh alone.
  std::priority_queue<std::pair<double, uint64_t>> queue;
  // Bisection of a face whose longest edge is l makes about (l / max_length)^2 pieces, and
  // each split adds two faces: far past 16 times that, something is wrong; stop (the
  // termination rests on splitting the longest edge of every selected face, which holds,
  // but a hang is never the answer).
  double cap = 1000;
  auto offer = [&](int32_t a, int32_t b) {
    const double l2 = length2(a, b);
    if (l2 > limit2) queue.push({l2, edge_key(a, b)});
  };
  for (int32_t f : faces) {
    if (f < 0 || size_t(f) >= selected.size()) continue;
    const auto& t = mesh.triangles[size_t(f)];
    double longest2 = 0;
    for (int e = 0; e < 3; ++e) longest2 = std::max(longest2, length2(t[size_t(e)], t[size_t((e + 1) % 3)]));
    cap += 16 * std::pow(std::sqrt(longest2 / limit2) + 1, 2);
    for (int e = 0; e < 3; ++e) {
      // Each edge once: from the face that holds it a -> b with the lower a, or from the
      // only selected one of its two faces.
      const int32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
      const EdgeFaces& on = edges[edge_key(a, b)];
      const int32_t other = on.f[0] == f ? on.f[1] : on.f[0];
      if (a < b || other < 0 || !selected[size_t(other)]) offer(a, b);
    }
  }
  while (!queue.empty()) {
    if (double(stats.splits) > cap) {
      stats.complete = false;
      break;
    }
    const uint64_t key = queue.top().second;
    queue.pop();
    auto it = edges.find(key);
    if (it == edges.end()) continue;  // split already (a key never comes back)
    if (!it->second.manifold()) {
      ++stats.skipped;
      continue;
    }
    const int32_t a = int32_t(key >> 32), b = int32_t(key & 0xffffffffu);
    int32_t f1 = it->second.f[0], f2 = it->second.f[1];
    std::array<int32_t, 3> t1 = mesh.triangles[size_t(f1)], t2 = mesh.triangles[size_t(f2)];
    if (!starting_with(t1, a, b)) {
      std::swap(f1, f2);
      std::swap(t1, t2);
    }
    if (!starting_with(t1, a, b) || !starting_with(t2, b, a)) {  // inconsistent orientation
      ++stats.skipped;
      continue;
    }
    const int32_t c = t1[2], d = t2[2];
    const int32_t m = int32_t(mesh.vertices.size());
    mesh.vertices.push_back(0.5 * (mesh.vertices[size_t(a)] + mesh.vertices[size_t(b)]));
    const int32_t f3 = int32_t(mesh.triangles.size()), f4 = f3 + 1;
    // (a, b, c) -> (a, m, c) + (m, b, c); (b, a, d) -> (b, m, d) + (m, a, d).
    mesh.triangles[size_t(f1)] = {a, m, c};
    mesh.triangles[size_t(f2)] = {b, m, d};
    mesh.triangles.push_back({m, b, c});
    mesh.triangles.push_back({m, a, d});
    selected.push_back(selected[size_t(f1)]);
    selected.push_back(selected[size_t(f2)]);
    edges.erase(it);
    edges[edge_key(b, c)].replace(f1, f3);
    edges[edge_key(a, d)].replace(f2, f4);
    auto set = [&](int32_t u, int32_t v, int32_t g, int32_t h) {
      EdgeFaces& e = edges[edge_key(u, v)];
      e.f[0] = g;
      e.f[1] = h;
    };
    set(a, m, f1, f4);
    set(m, b, f3, f2);
    set(m, c, f1, f3);
    set(m, d, f2, f4);
    ++stats.splits;
    // The halves bound a piece of each face; the new diagonals only their own face's
    // pieces, so an unselected neighbour is split along the shared edge and no further.
    offer(a, m);
    offer(m, b);
    if (selected[size_t(f1)]) offer(m, c);
    if (selected[size_t(f2)]) offer(m, d);
  }
  return stats;
}

}  // namespace interlock::detail
