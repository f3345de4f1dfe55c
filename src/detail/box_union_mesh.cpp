// box_union_mesh.cpp — boundary quads, gluing by grid edge, union-find corners, split offsets.
#include "detail/box_union_mesh.h"

#include <algorithm>
#include <numeric>

#include "interlock/result.h"

namespace interlock::detail {

namespace {

struct Quad {
  std::array<int64_t, 4> corners;  ///< lattice point ids, counter-clockwise seen from outside
  int64_t cell;                    ///< the occupied cell it bounds
  int8_t direction;                ///< 0..5: +x, -x, +y, -y, +z, -z (its outward normal)
};

struct EdgeUse {
  int64_t lo, hi;  ///< undirected edge: the smaller and larger point id
  int64_t quad;
  int corner;      ///< the edge runs from corner `corner` to corner `corner + 1` of the quad
};

struct UnionFind {
  std::vector<int64_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), int64_t(0)); }
  int64_t find(int64_t x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  }
  void unite(int64_t a, int64_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
  }
};

}  // namespace

BoxUnionMesh build_box_union_mesh(const RectilinearOccupancy& grid, double split_offset) {
  const auto n = grid.dims();
  INTERLOCK_ASSERT(int64_t(grid.occupied.size()) == n[0] * n[1] * n[2], "occupancy size");
  const std::array<int64_t, 3> p{n[0] + 1, n[1] + 1, n[2] + 1};  // lattice points per axis
  auto point_id = [&](const std::array<int64_t, 3>& q) { return (q[2] * p[1] + q[1]) * p[0] + q[0]; };
  auto occupied = [&](std::array<int64_t, 3> q) {
    for (int a = 0; a < 3; ++a)
      if (q[size_t(a)] < 0 || q[size_t(a)] >= n[size_t(a)]) return false;
    return grid.occupied[size_t((q[2] * n[1] + q[1]) * n[0] + q[0])] != 0;
  };

  // 1. One quad per occupied cell face whose neighbour is empty.
  std::vector<Quad> quads;
  for (int64_t z = 0; z < n[2]; ++z)
    for (int64_t y = 0; y < n[1]; ++y)
      for (int64_t x = 0; x < n[0]; ++x) {
        const std::array<int64_t, 3> c{x, y, z};
        if (!occupied(c)) continue;
        for (int d = 0; d < 6; ++d) {
          const int a = d >> 1, s = (d & 1) ? -1 : 1;
          std::array<int64_t, 3> nb = c;
          nb[size_t(a)] += s;
          if (occupied(nb)) continue;
          const int u = (a + 1) % 3, v = (a + 2) % 3;
          std::array<int64_t, 3> base = c;
          if (s > 0) base[size_t(a)] += 1;
          static constexpr int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          Quad q{{}, (z * n[1] + y) * n[0] + x, int8_t(d)};
          for (int k = 0; k < 4; ++k) {
            const int m = s > 0 ? k : 3 - k;  // reversed order for -a keeps the normal outward
            std::array<int64_t, 3> corner = base;
            corner[size_t(u)] += du[m];
            corner[size_t(v)] += dv[m];
            q.corners[size_t(k)] = point_id(corner);
          }
          quads.push_back(q);
        }
      }

  BoxUnionMesh out;
  if (quads.empty()) return out;

  // 2. Glue quads across grid edges: two uses glue directly; four uses (two cells meeting
  //    diagonally) glue the two quads of the same cell.
  std::vector<EdgeUse> uses;
  uses.reserve(quads.size() * 4);
  for (size_t qi = 0; qi < quads.size(); ++qi)
    for (int k = 0; k < 4; ++k) {
      const int64_t a = quads[qi].corners[size_t(k)], b = quads[qi].corners[size_t((k + 1) % 4)];
      uses.push_back({std::min(a, b), std::max(a, b), int64_t(qi), k});
    }
  std::sort(uses.begin(), uses.end(), [&](const EdgeUse& l, const EdgeUse& r) {
    if (l.lo != r.lo) return l.lo < r.lo;
    if (l.hi != r.hi) return l.hi < r.hi;
    const int64_t cl = quads[size_t(l.quad)].cell, cr = quads[size_t(r.quad)].cell;
    return cl != cr ? cl < cr : l.quad < r.quad;
  });
  UnionFind corners(quads.size() * 4);
  auto node = [](int64_t quad, int corner) { return quad * 4 + (corner & 3); };
  auto glue = [&](const EdgeUse& e, const EdgeUse& f) {
    // e runs p -> q in its quad, f runs q -> p in its (opposite orientation, checked).
    const int64_t ep = quads[size_t(e.quad)].corners[size_t(e.corner)];
    const int64_t fq = quads[size_t(f.quad)].corners[size_t(f.corner)];
    INTERLOCK_ASSERT(ep != fq, "glued quads run an edge the same way");
    corners.unite(node(e.quad, e.corner), node(f.quad, f.corner + 1));
    corners.unite(node(e.quad, e.corner + 1), node(f.quad, f.corner));
  };
  std::vector<size_t> diagonal;  // first of the four uses of each diagonal contact edge
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const size_t count = j - i;
    INTERLOCK_ASSERT(count == 2 || count == 4, "a grid edge with an odd number of quads");
    if (count == 2) {
      glue(uses[i], uses[i + 1]);
    } else {
      // Sorted by cell: uses i, i+1 belong to one cell, i+2, i+3 to the other.
      INTERLOCK_ASSERT(quads[size_t(uses[i].quad)].cell == quads[size_t(uses[i + 1].quad)].cell, "diagonal edge pairing");
      glue(uses[i], uses[i + 1]);
      glue(uses[i + 2], uses[i + 3]);
      diagonal.push_back(i);
      ++out.nonmanifold_edges;
    }
    i = j;
  }

  // 3. Vertices: one per class of glued corners, numbered in order of first appearance.
  std::vector<int32_t> vertex_of(quads.size() * 4, -1);
  std::vector<int64_t> class_vertex(quads.size() * 4, -1);
  std::vector<int64_t> vertex_point;
  for (size_t k = 0; k < vertex_of.size(); ++k) {
    const int64_t root = corners.find(int64_t(k));
    if (class_vertex[size_t(root)] < 0) {
      class_vertex[size_t(root)] = int64_t(vertex_point.size());
      vertex_point.push_back(quads[k / 4].corners[k % 4]);
    }
    vertex_of[k] = int32_t(class_vertex[size_t(root)]);
  }
  TriMesh& mesh = out.mesh;
  mesh.vertices.resize(vertex_point.size());
  for (size_t v = 0; v < vertex_point.size(); ++v) {
    int64_t id = vertex_point[v];
    const int64_t x = id % p[0], y = (id / p[0]) % p[1], z = id / (p[0] * p[1]);
    mesh.vertices[v] = {grid.planes[0][size_t(x)], grid.planes[1][size_t(y)], grid.planes[2][size_t(z)]};
  }

  // 4. Points that became several vertices: move each copy into its own solid.
  std::vector<int64_t> order(vertex_point.size());
  std::iota(order.begin(), order.end(), int64_t(0));
  std::sort(order.begin(), order.end(), [&](int64_t a, int64_t b) {
    return vertex_point[size_t(a)] != vertex_point[size_t(b)] ? vertex_point[size_t(a)] < vertex_point[size_t(b)] : a < b;
  });
  std::vector<uint8_t> split(vertex_point.size(), 0);
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && vertex_point[size_t(order[j])] == vertex_point[size_t(order[i])]) ++j;
    if (j - i > 1) {
      for (size_t k = i; k < j; ++k) split[size_t(order[k])] = 1;
      out.split_vertices += int64_t(j - i - 1);
    }
    i = j;
  }
  if (out.split_vertices > 0) {
    // Towards the cells of the copy's own fan (sum of their octant signs per axis): into the
    // solid at convex contacts, into the copy's own cavity where two cavities meet.
    std::vector<std::array<int, 3>> towards(vertex_point.size(), {0, 0, 0});
    std::vector<std::pair<int32_t, int64_t>> fan_cells;  // (vertex, occupied cell), distinct
    for (size_t k = 0; k < vertex_of.size(); ++k)
      if (split[size_t(vertex_of[k])]) fan_cells.push_back({vertex_of[k], quads[k / 4].cell});
    std::sort(fan_cells.begin(), fan_cells.end());
    fan_cells.erase(std::unique(fan_cells.begin(), fan_cells.end()), fan_cells.end());
    for (const auto& [v, cell] : fan_cells) {
      const int64_t id = vertex_point[size_t(v)];
      const int64_t point[3] = {id % p[0], (id / p[0]) % p[1], id / (p[0] * p[1])};
      const int64_t c[3] = {cell % n[0], (cell / n[0]) % n[1], cell / (n[0] * n[1])};
      for (int a = 0; a < 3; ++a) towards[size_t(v)][size_t(a)] += c[a] == point[a] ? 1 : -1;
    }
    for (size_t v = 0; v < split.size(); ++v) {
      if (!split[v]) continue;
      for (int a = 0; a < 3; ++a) {
        const int s = towards[v][size_t(a)];
        if (s != 0) mesh.vertices[v][a] += s > 0 ? split_offset : -split_offset;
      }
    }
  }

  // 5. A diagonal contact edge whose two ends stayed single vertices (the cells connect
  //    elsewhere around both ends) would be one edge of four faces: give each cell's side
  //    its own midpoint, moved into that cell, so the contact becomes a slit.
  std::vector<std::array<int32_t, 4>> midpoint(quads.size(), {-1, -1, -1, -1});
  for (size_t i : diagonal) {
    auto ends = [&](const EdgeUse& e) {
      const int32_t a = vertex_of[size_t(node(e.quad, e.corner))], b = vertex_of[size_t(node(e.quad, e.corner + 1))];
      return std::array<int32_t, 2>{std::min(a, b), std::max(a, b)};
    };
    if (ends(uses[i]) != ends(uses[i + 2])) continue;
    for (size_t side = i; side < i + 4; side += 2) {
      const Quad& q = quads[size_t(uses[side].quad)];
      const int64_t lo = uses[side].lo, hi = uses[side].hi;
      const int64_t c[3] = {q.cell % n[0], (q.cell / n[0]) % n[1], q.cell / (n[0] * n[1])};
      const int64_t a[3] = {lo % p[0], (lo / p[0]) % p[1], lo / (p[0] * p[1])};
      const int64_t b[3] = {hi % p[0], (hi / p[0]) % p[1], hi / (p[0] * p[1])};
      Vec3 m;
      for (int ax = 0; ax < 3; ++ax) {
        const double pa = grid.planes[size_t(ax)][size_t(a[ax])], pb = grid.planes[size_t(ax)][size_t(b[ax])];
        m[ax] = 0.5 * (pa + pb);
        if (a[ax] == b[ax]) m[ax] += c[ax] == a[ax] ? split_offset : -split_offset;
      }
      const int32_t id = int32_t(mesh.vertices.size());
      mesh.vertices.push_back(m);
      for (size_t u = side; u < side + 2; ++u) midpoint[size_t(uses[u].quad)][size_t(uses[u].corner)] = id;
      ++out.split_vertices;
    }
  }

  // 6. Triangles: two per quad; a quad with midpoints is fanned from its first midpoint.
  mesh.triangles.reserve(quads.size() * 2);
  for (size_t qi = 0; qi < quads.size(); ++qi) {
    const int32_t* v = &vertex_of[qi * 4];
    const auto& mid = midpoint[qi];
    if (mid[0] < 0 && mid[1] < 0 && mid[2] < 0 && mid[3] < 0) {
      mesh.triangles.push_back({v[0], v[1], v[2]});
      mesh.triangles.push_back({v[0], v[2], v[3]});
      continue;
    }
    std::vector<int32_t> polygon;
    for (int k = 0; k < 4; ++k) {
      polygon.push_back(v[k]);
      if (mid[size_t(k)] >= 0) polygon.push_back(mid[size_t(k)]);
    }
    size_t start = 0;
    for (size_t k = 0; k < polygon.size(); ++k)
      if (std::find(mid.begin(), mid.end(), polygon[k]) != mid.end()) {
        start = k;
        break;
      }
    for (size_t k = 1; k + 1 < polygon.size(); ++k)
      mesh.triangles.push_back({polygon[start], polygon[(start + k) % polygon.size()],
                                polygon[(start + k + 1) % polygon.size()]});
  }
  return out;
}

}  // namespace interlock::detail
