// mesh_topology.cpp — edge census, boundary loops, fans, components and genus.
#include "detail/mesh_topology.h"

#include <algorithm>
#include <numeric>

namespace interlock::detail {
namespace {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  size_t find(size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(size_t a, size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<size_t> parent_;
};

struct HalfEdge {
  int32_t lo, hi;   // undirected key
  int32_t from;     // directed origin
  int32_t face;
  int32_t corner;   // 0..2: the edge runs from corner to corner+1
  bool operator<(const HalfEdge& o) const {
    if (lo != o.lo) return lo < o.lo;
    if (hi != o.hi) return hi < o.hi;
    return face < o.face || (face == o.face && corner < o.corner);
  }
};

}  // namespace

bool is_degenerate_triangle(const TriMesh& mesh, int64_t face) {
  const auto& t = mesh.triangles[static_cast<size_t>(face)];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 a = mesh.vertices[static_cast<size_t>(t[0])];
  const Vec3 b = mesh.vertices[static_cast<size_t>(t[1])];
  const Vec3 c = mesh.vertices[static_cast<size_t>(t[2])];
  const Vec3 ab = b - a, ac = c - a, bc = c - b;
  const double longest = std::max({dot(ab, ab), dot(ac, ac), dot(bc, bc)});
  // Twice the area against the longest edge squared: the sine of the largest angle's
  // neighbour scale. Below 1e-12 the corners are collinear to double precision.
  return norm(cross(ab, ac)) <= 1e-12 * longest;
}

Topology analyze_topology(const TriMesh& mesh) {
  Topology topo;
  const size_t nf = mesh.triangles.size();
  const size_t nv = mesh.vertices.size();
  // The halfedges in HalfEdge's order: counted into buckets by their lower vertex (faces
  // and corners ascending within each, as they are generated), then each bucket, a
  // vertex's few edges, ordered by the upper vertex keeping that order. The same array as
  // std::sort's, at a fraction of its cost (a 62,680-face mesh: 188,040 halfedges).
  std::vector<int64_t> bucket(nv + 1, 0);
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    if (is_degenerate_triangle(mesh, static_cast<int64_t>(f))) {
      ++topo.degenerate_faces;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // no proper edges
    for (int c = 0; c < 3; ++c)
      ++bucket[static_cast<size_t>(std::min(t[static_cast<size_t>(c)], t[static_cast<size_t>((c + 1) % 3)])) + 1];
  }
  for (size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<HalfEdge> halfedges(static_cast<size_t>(bucket[nv]));
  {
    std::vector<int64_t> fill(bucket.begin(), bucket.end() - 1);
    for (size_t f = 0; f < nf; ++f) {
      const auto& t = mesh.triangles[f];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      for (int c = 0; c < 3; ++c) {
        const int32_t a = t[static_cast<size_t>(c)], b = t[static_cast<size_t>((c + 1) % 3)];
        const int32_t lo = std::min(a, b);
        halfedges[static_cast<size_t>(fill[static_cast<size_t>(lo)]++)] = {lo, std::max(a, b), a, static_cast<int32_t>(f), c};
      }
    }
  }
  for (size_t v = 0; v < nv; ++v)  // insertion sort: stable, and no buffer for a few elements
    for (int64_t i = bucket[v] + 1; i < bucket[v + 1]; ++i) {
      const HalfEdge h = halfedges[static_cast<size_t>(i)];
      int64_t j = i;
      for (; j > bucket[v] && halfedges[static_cast<size_t>(j - 1)].hi > h.hi; --j)
        halfedges[static_cast<size_t>(j)] = halfedges[static_cast<size_t>(j - 1)];
      halfedges[static_cast<size_t>(j)] = h;
    }

  // Corners (face, corner) of the same vertex are one fan when joined by a manifold edge.
  UnionFind corners(3 * nf);
  std::vector<std::pair<int32_t, int32_t>> boundary;  // boundary loop halfedges (from, to)
  for (size_t i = 0; i < halfedges.size();) {
    size_t j = i;
    while (j < halfedges.size() && halfedges[j].lo == halfedges[i].lo &&
           halfedges[j].hi == halfedges[i].hi)
      ++j;
    const size_t uses = j - i;
    ++topo.edges;
    if (uses == 1) {
      ++topo.boundary_edges;
      const HalfEdge& h = halfedges[i];
      const int32_t to = h.from == h.lo ? h.hi : h.lo;
      boundary.emplace_back(to, h.from);  // the hole runs against its face
    } else if (uses == 2) {
      const HalfEdge &h0 = halfedges[i], &h1 = halfedges[i + 1];
      if (h0.from == h1.from) {
        ++topo.inconsistent_edges;
      }
      // Join the corners at both ends of the edge across the two faces.
      auto corner_of = [&](const HalfEdge& h, int32_t vertex) -> size_t {
        const auto& t = mesh.triangles[static_cast<size_t>(h.face)];
        for (size_t c = 0; c < 3; ++c)
          if (t[c] == vertex) return 3 * static_cast<size_t>(h.face) + c;
        return 0;
      };
      corners.unite(corner_of(h0, h0.lo), corner_of(h1, h0.lo));
      corners.unite(corner_of(h0, h0.hi), corner_of(h1, h0.hi));
    } else {
      ++topo.nonmanifold_edges;
    }
    i = j;
  }

  // Fans per vertex.
  std::vector<size_t> first_root(nv, SIZE_MAX);
  std::vector<bool> counted(nv, false), referenced(nv, false);
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    for (size_t c = 0; c < 3; ++c) {
      const auto v = static_cast<size_t>(t[c]);
      referenced[v] = true;
      const size_t root = corners.find(3 * f + c);
      if (first_root[v] == SIZE_MAX) {
        first_root[v] = root;
      } else if (first_root[v] != root && !counted[v]) {
        counted[v] = true;
        ++topo.nonmanifold_vertices;
      }
    }
  }
  for (size_t v = 0; v < nv; ++v)
    if (!referenced[v]) ++topo.unreferenced_vertices;

  // Holes: trace boundary halfedges into loops (exact for manifold boundaries).
  if (!boundary.empty()) {
    std::sort(boundary.begin(), boundary.end());
    std::vector<bool> used(boundary.size(), false);
    auto find_unused_from = [&](int32_t v) -> size_t {
      auto it = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(v, INT32_MIN));
      for (; it != boundary.end() && it->first == v; ++it) {
        const auto k = static_cast<size_t>(it - boundary.begin());
        if (!used[k]) return k;
      }
      return SIZE_MAX;
    };
    for (size_t s = 0; s < boundary.size(); ++s) {
      if (used[s]) continue;
      const int32_t start = boundary[s].first;
      size_t k = s;
      while (k != SIZE_MAX) {
        used[k] = true;
        const int32_t next = boundary[k].second;
        if (next == start) break;
        k = find_unused_from(next);
      }
      ++topo.holes;  // a closed loop, or an open chain where the boundary is not manifold
    }
  }

  // Components through shared vertices; genus per component from Euler's formula.
  UnionFind faces(nf + nv);
  for (size_t f = 0; f < nf; ++f)
    for (size_t c = 0; c < 3; ++c) faces.unite(f, nf + static_cast<size_t>(mesh.triangles[f][c]));
  topo.face_component.assign(nf, -1);
  std::vector<int32_t> component_of_root(nf + nv, -1);
  for (size_t f = 0; f < nf; ++f) {
    const size_t root = faces.find(f);
    if (component_of_root[root] < 0) component_of_root[root] = static_cast<int32_t>(topo.components++);
    topo.face_component[f] = component_of_root[root];
  }
  std::vector<int64_t> chi(static_cast<size_t>(topo.components), 0);
  for (size_t f = 0; f < nf; ++f) chi[static_cast<size_t>(topo.face_component[f])] += 1;
  for (size_t v = 0; v < nv; ++v)
    if (referenced[v]) chi[static_cast<size_t>(component_of_root[faces.find(nf + v)])] += 1;
  for (size_t i = 0; i < halfedges.size();) {
    size_t j = i;
    while (j < halfedges.size() && halfedges[j].lo == halfedges[i].lo &&
           halfedges[j].hi == halfedges[i].hi)
      ++j;
    chi[static_cast<size_t>(topo.face_component[static_cast<size_t>(halfedges[i].face)])] -= 1;
    i = j;
  }
  for (int64_t c : chi) topo.genus += (2 - c) / 2;
  return topo;
}

}  // namespace interlock::detail
