// material_boxes.cpp — clipped-triangle and corner bounding boxes per voxel.
#include "interlock/material_boxes.h"

#include <algorithm>
#include <cmath>

namespace interlock {

bool fits_build_volume(const MaterialBox& box, const std::array<double, 3>& limit_mm, double slack_mm) {
  if (box.empty()) return true;
  std::array<double, 3> e{box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  std::array<double, 3> w = limit_mm;
  std::sort(e.begin(), e.end());
  std::sort(w.begin(), w.end());
  for (int a = 0; a < 3; ++a)
    if (e[size_t(a)] > w[size_t(a)] - slack_mm) return false;
  return true;
}

namespace {

/// Sutherland-Hodgman: the part of the convex polygon `poly` with coordinate `axis` on the
/// kept side of `value` (`keep_below`: <= value).
void clip(std::vector<Vec3>& poly, std::vector<Vec3>& tmp, int axis, double value, bool keep_below) {
  tmp.clear();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % n];
    const double da = keep_below ? value - a[axis] : a[axis] - value;
    const double db = keep_below ? value - b[axis] : b[axis] - value;
    if (da >= 0) tmp.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      Vec3 p = a + (b - a) * t;
      p[axis] = value;  // exactly on the plane
      tmp.push_back(p);
    }
  }
  poly.swap(tmp);
}

/// The box of `tri` clipped to [lo, hi]; empty when they do not meet.
MaterialBox clipped_box(const std::array<Vec3, 3>& tri, const Vec3& lo, const Vec3& hi, std::vector<Vec3>& poly,
                        std::vector<Vec3>& tmp) {
  poly.assign(tri.begin(), tri.end());
  for (int a = 0; a < 3 && !poly.empty(); ++a) {
    clip(poly, tmp, a, lo[a], false);
    if (!poly.empty()) clip(poly, tmp, a, hi[a], true);
  }
  MaterialBox box;
  for (const Vec3& p : poly) box.add(p);
  return box;
}

}  // namespace

std::vector<MaterialBox> material_reach_boxes(const TriMesh& model, const VoxelGrid& grid) {
  const GridSpec& s = grid.spec;
  const double h = s.voxel_size;
  const auto& d = s.dims;
  std::vector<MaterialBox> own(size_t(s.cell_count()));
  auto cell_of = [&](double v, int a) {
    return std::clamp(int(std::floor((v - s.origin[a]) / h)), 0, d[size_t(a)] - 1);
  };
  std::vector<Vec3> poly, tmp;
  // The surface inside each voxel: a triangle within one voxel adds its own box (most of
  // them); others are clipped to every voxel their box meets.
  for (const auto& t : model.triangles) {
    const std::array<Vec3, 3> tri{model.vertices[size_t(t[0])], model.vertices[size_t(t[1])], model.vertices[size_t(t[2])]};
    int lo[3], hi[3];
    bool inside_grid = true;  // (the grid covers the model; other triangles get clipped)
    for (int a = 0; a < 3; ++a) {
      const double mn = std::min({tri[0][a], tri[1][a], tri[2][a]});
      const double mx = std::max({tri[0][a], tri[1][a], tri[2][a]});
      lo[a] = cell_of(mn, a);
      hi[a] = cell_of(mx, a);
      inside_grid = inside_grid && mn >= s.origin[a] && mx <= s.origin[a] + d[size_t(a)] * h;
      // A point on a voxel face belongs to both voxels.
      if (lo[a] > 0 && mn <= s.origin[a] + lo[a] * h) --lo[a];
      if (hi[a] + 1 < d[size_t(a)] && mx >= s.origin[a] + (hi[a] + 1) * h) ++hi[a];
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const Vec3 cmin = s.cell_min(x, y, z);
          const Vec3 cmax = cmin + Vec3{h, h, h};
          MaterialBox& box = own[size_t(s.cell_index(x, y, z))];
          if (inside_grid && lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2]) {
            for (const Vec3& p : tri) box.add(p);
          } else {
            box.add(clipped_box(tri, cmin, cmax, poly, tmp));
          }
        }
  }
  // Voxel corners inside the solid (the faces' extremes that are not on the surface).
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex c = s.cell_index(x, y, z);
        const uint8_t corners = grid.cells[size_t(c)].corners;
        const Vec3 cmin = s.cell_min(x, y, z);
        for (int i = 0; i < 8; ++i)
          if (corners & (1u << i)) own[size_t(c)].add(cmin + Vec3{(i & 1) * h, ((i >> 1) & 1) * h, ((i >> 2) & 1) * h});
      }
  // Reach: a cell's own box, plus what empty neighbours hold within h/2 of it.
  std::vector<MaterialBox> reach = own;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex e = s.cell_index(x, y, z);
        if (grid.cells[size_t(e)].type != VoxelType::Empty || own[size_t(e)].empty()) continue;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int q[3] = {x + dx, y + dy, z + dz};
              if ((dx | dy | dz) == 0 || q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= d[0] || q[1] >= d[1] || q[2] >= d[2])
                continue;
              const CellIndex c = s.cell_index(q[0], q[1], q[2]);
              if (grid.cells[size_t(c)].type == VoxelType::Empty) continue;
              // The part of e within h/2 of c: intersect e's material box with it.
              const Vec3 cmin = s.cell_min(q[0], q[1], q[2]);
              MaterialBox b = own[size_t(e)];
              for (int a = 0; a < 3; ++a) {
                b.lo[a] = std::max(b.lo[a], cmin[a] - 0.5 * h);
                b.hi[a] = std::min(b.hi[a], cmin[a] + 1.5 * h);
              }
              reach[size_t(c)].add(b);
            }
      }
  for (size_t c = 0; c < reach.size(); ++c)
    if (grid.cells[c].type == VoxelType::Empty) reach[c] = MaterialBox{};
  return reach;
}

std::vector<CellIndex> reach_owners(const VoxelGrid& grid, const std::vector<uint8_t>& domain) {
  const GridSpec& s = grid.spec;
  const auto& d = s.dims;
  const size_t n = size_t(s.cell_count());
  std::vector<CellIndex> owner(n, -1), queue;
  for (size_t c = 0; c < n; ++c)
    if (domain[c]) {
      owner[c] = CellIndex(c);
      queue.push_back(CellIndex(c));
    }
  for (size_t head = 0; head < queue.size(); ++head) {
    const CellIndex c = queue[head];
    const auto q = s.cell_coords(c);
    for (int dir = 0; dir < 6; ++dir) {
      auto r = q;
      r[size_t(dir >> 1)] += (dir & 1) ? -1 : 1;
      if (r[size_t(dir >> 1)] < 0 || r[size_t(dir >> 1)] >= d[size_t(dir >> 1)]) continue;
      const CellIndex nb = s.cell_index(r[0], r[1], r[2]);
      if (owner[size_t(nb)] >= 0 || grid.cells[size_t(nb)].type == VoxelType::Empty) continue;
      if (!(grid.cells[size_t(c)].contact[size_t(dir)] > 0)) continue;
      owner[size_t(nb)] = owner[size_t(c)];
      queue.push_back(nb);
    }
  }
  return owner;
}

std::vector<MaterialBox> expected_reach_in_voxels(const VoxelGrid& grid, const std::vector<MaterialBox>& material,
                                                  const std::vector<uint8_t>& domain) {
  const GridSpec& s = grid.spec;
  const size_t n = size_t(s.cell_count());
  const std::vector<CellIndex> owner = reach_owners(grid, domain);
  std::vector<MaterialBox> reach(n);
  const double h = s.voxel_size;
  for (size_t c = 0; c < n; ++c) {
    if (owner[c] < 0 || material[c].empty()) continue;
    MaterialBox b{(material[c].lo - s.origin) * (1 / h), (material[c].hi - s.origin) * (1 / h)};
    reach[size_t(owner[c])].add(b);
  }
  return reach;
}

}  // namespace interlock
