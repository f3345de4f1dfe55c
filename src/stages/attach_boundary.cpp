// attach_boundary.cpp — Algorithm 1 with per-part rear maps for the sweep test.
#include "interlock/attach_boundary.h"

#include <algorithm>
#include <climits>

namespace interlock {
namespace {

struct Attacher {
  PartLayout& g;
  const VoxelGrid& grid;
  const AttachOptions& o;
  int n;
  // rear[k][column]: the rear-most coordinate of part k along its axis on that column
  // (min for a + direction, max for a -), or a sentinel when the column has none.
  std::vector<std::vector<int>> rear;
  std::vector<std::array<int, 6>> box;  // per part: lo xyz, hi xyz
  std::vector<MaterialBox> material_box;  // per part, with AttachOptions::material
  bool by_material;

  Attacher(PartLayout& layout, const VoxelGrid& vg, const AttachOptions& options)
      : g(layout), grid(vg), o(options), n(layout.part_count) {
    by_material = o.material && o.material->size() == layout.labels.size() && o.build_volume_mm[0] > 0;
    material_box.resize(size_t(n));
    rear.resize(size_t(n));
    box.assign(size_t(n), {INT_MAX, INT_MAX, INT_MAX, INT_MIN, INT_MIN, INT_MIN});
    for (int k = 0; k < n; ++k) {
      const int d = g.directions[size_t(k)];
      if (d >= 0) rear[size_t(k)].assign(size_t(columns(d >> 1)), (d & 1) ? INT_MIN : INT_MAX);
    }
    for (CellIndex c = 0; c < CellIndex(g.labels.size()); ++c)
      if (g.labels[size_t(c)] > 0) add(c, g.labels[size_t(c)]);
  }

  std::array<int, 3> coords(CellIndex c) const { return {c % g.dims[0], (c / g.dims[0]) % g.dims[1], c / (g.dims[0] * g.dims[1])}; }
  int64_t columns(int axis) const { return g.cell_count() / g.dims[size_t(axis)]; }
  int64_t column(const std::array<int, 3>& q, int axis) const {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    return int64_t(q[size_t(v)]) * g.dims[size_t(u)] + q[size_t(u)];
  }
  CellIndex neighbour(CellIndex c, int d) const {
    std::array<int, 3> q = coords(c);
    q[size_t(d >> 1)] += (d & 1) ? -1 : 1;
    if (q[size_t(d >> 1)] < 0 || q[size_t(d >> 1)] >= g.dims[size_t(d >> 1)]) return -1;
    return g.index(q[0], q[1], q[2]);
  }

  void add(CellIndex c, PartId k) {
    g.labels[size_t(c)] = k;
    const std::array<int, 3> q = coords(c);
    if (by_material) material_box[size_t(k - 1)].add((*o.material)[size_t(c)]);
    auto& b = box[size_t(k - 1)];
    for (int a = 0; a < 3; ++a) {
      b[size_t(a)] = std::min(b[size_t(a)], q[size_t(a)]);
      b[size_t(a + 3)] = std::max(b[size_t(a + 3)], q[size_t(a)]);
    }
    const int d = g.directions[size_t(k - 1)];
    if (d < 0) return;
    int& r = rear[size_t(k - 1)][size_t(column(q, d >> 1))];
    r = (d & 1) ? std::max(r, q[size_t(d >> 1)]) : std::min(r, q[size_t(d >> 1)]);
  }

  bool fits(CellIndex c, PartId k) const {
    if (by_material) {
      MaterialBox b = material_box[size_t(k - 1)];
      b.add((*o.material)[size_t(c)]);
      return fits_build_volume(b, o.build_volume_mm);
    }
    if (o.build_volume[0] <= 0) return true;
    const std::array<int, 3> q = coords(c);
    const auto& b = box[size_t(k - 1)];
    std::array<int, 3> e, w = o.build_volume;
    for (int a = 0; a < 3; ++a) e[size_t(a)] = std::max(b[size_t(a + 3)], q[size_t(a)]) - std::min(b[size_t(a)], q[size_t(a)]) + 1;
    std::sort(e.begin(), e.end());
    std::sort(w.begin(), w.end());
    return e[0] <= w[0] && e[1] <= w[1] && e[2] <= w[2];
  }

  /// In the sweep of an earlier part (strictly ahead of its rear-most cell on the column).
  bool in_earlier_sweep(CellIndex c, PartId k) const {
    const std::array<int, 3> q = coords(c);
    for (int j = 1; j < k; ++j) {
      const int d = g.directions[size_t(j - 1)];
      const int r = rear[size_t(j - 1)][size_t(column(q, d >> 1))];
      const int x = q[size_t(d >> 1)];
      if ((d & 1) ? (r != INT_MIN && x < r) : (r != INT_MAX && x > r)) return true;
    }
    return false;
  }

  /// A later part lies ahead of c along k's direction.
  bool blocked_ahead(CellIndex c, PartId k) const {
    const int d = g.directions[size_t(k - 1)];
    if (d < 0) return false;  // the last part never moves
    for (CellIndex q = neighbour(c, d); q >= 0; q = neighbour(q, d))
      if (g.labels[size_t(q)] > k) return true;
    return false;
  }

  /// The index of the first part whose sweep holds c (n + 1 when none): c may only join
  /// parts up to that one.
  int limit(CellIndex c) const {
    for (int j = 1; j < n; ++j)
      if (in_earlier_sweep(c, PartId(j + 1)) && !in_earlier_sweep(c, PartId(j))) return j;
    return n + 1;
  }

  /// The contact fraction of the face between c and its neighbour across d.
  float contact(CellIndex c, int d, CellIndex q) const {
    return face_contact(grid, c, d, q);
  }
};

}  // namespace

AttachReport attach_boundary_voxels(PartLayout& layout, const VoxelGrid& grid, const VoxelClasses& classes,
                                    const AttachOptions& options) {
  AttachReport report;
  Attacher at(layout, grid, options);
  std::vector<CellIndex> pending;
  for (CellIndex c = 0; c < CellIndex(layout.labels.size()); ++c)
    if (layout.labels[size_t(c)] == 0 && classes.roles[size_t(c)] != CellRole::Outside) pending.push_back(c);
  // Forced pass (ALGORITHM.md §4.3): a voxel in the sweep of part j can only join a part
  // up to j. Grow each part j into the unattached voxels of its own sweep first, by
  // breadth-first search from the part, with Algorithm 1's checks; otherwise a voxel in
  // the key's exit path can end up touching only later parts and stay unattached.
  if (options.forced_pass)
    for (int j = 1; j < layout.part_count; ++j) {
      std::vector<CellIndex> queue;
      for (CellIndex c = 0; c < CellIndex(layout.labels.size()); ++c)
        if (layout.labels[size_t(c)] == j) queue.push_back(c);
      for (size_t h = 0; h < queue.size(); ++h)
        for (int d = 0; d < 6; ++d) {
          const CellIndex v = at.neighbour(queue[h], d);
          if (v < 0 || layout.labels[size_t(v)] != 0 || classes.roles[size_t(v)] == CellRole::Outside) continue;
          if (at.limit(v) != j) continue;
          if (connection_of(at.contact(queue[h], d, v)) <= Connection::Weak || !at.fits(v, PartId(j)) ||
              at.in_earlier_sweep(v, PartId(j)) || at.blocked_ahead(v, PartId(j)))
            continue;
          at.add(v, PartId(j));
          ++report.forced;
          queue.push_back(v);
        }
    }
  for (CellIndex& c : pending)
    if (layout.labels[size_t(c)] != 0) c = -1;
  pending.erase(std::remove(pending.begin(), pending.end(), CellIndex(-1)), pending.end());
  report.attached += report.forced;
  // The planned parts first: a voxel joins its owner's part when that part is a
  // neighbour over a normal or strong face and takes it under Algorithm 1's checks.
  if (options.owner && options.owner->size() == layout.labels.size())
    for (int64_t attached = 1; attached > 0 && !pending.empty();) {
      attached = 0;
      std::vector<CellIndex> left;
      for (CellIndex v : pending) {
        const CellIndex o = (*options.owner)[size_t(v)];
        const PartId k = o >= 0 ? layout.labels[size_t(o)] : PartId(0);
        bool joined = false;
        if (k > 0 && at.fits(v, k) && !at.in_earlier_sweep(v, k) && !at.blocked_ahead(v, k))
          for (int d = 0; d < 6 && !joined; ++d) {
            const CellIndex q = at.neighbour(v, d);
            if (q >= 0 && layout.labels[size_t(q)] == k && connection_of(at.contact(v, d, q)) >= Connection::Normal) {
              at.add(v, k);
              joined = true;
            }
          }
        if (joined)
          ++attached;
        else
          left.push_back(v);
      }
      report.by_owner += attached;
      report.attached += attached;
      pending.swap(left);
    }
  // Algorithm 1; then, if voxels are left, the same passes accepting weak connections
  // (contact in (0, 0.05]) as a last resort, counted apart (the caller decides).
  for (int round = 0; round < (options.weak_fallback ? 2 : 1) && !pending.empty(); ++round) {
    const Connection weakest = round == 0 ? Connection::Normal : Connection::Weak;
  while (!pending.empty()) {
    ++report.passes;
    int64_t attached = 0;
    std::vector<CellIndex> left;
    for (CellIndex v : pending) {
      // The neighbouring parts: strongest face contact and total contact area with each.
      PartId part[6];
      float best[6], area[6];
      int count = 0;
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = at.neighbour(v, d);
        if (q < 0 || layout.labels[size_t(q)] == 0) continue;
        const PartId k = layout.labels[size_t(q)];
        const float f = at.contact(v, d, q);
        int i = 0;
        while (i < count && part[i] != k) ++i;
        if (i == count) {
          part[count] = k;
          best[count] = 0;
          area[count++] = 0;
        }
        best[i] = std::max(best[i], f);
        area[i] += f;
      }
      PartId chosen = 0;
      float chosen_area = -1;
      for (int i = 0; i < count; ++i) {
        const PartId k = part[i];
        if (connection_of(best[i]) < weakest) {
          ++report.rejected.weak_connection;
          continue;
        }
        if (!at.fits(v, k)) {
          ++report.rejected.build_volume;
          continue;
        }
        if (at.in_earlier_sweep(v, k)) {
          ++report.rejected.blocks_earlier;
          continue;
        }
        if (at.blocked_ahead(v, k)) {
          ++report.rejected.blocked_ahead;
          continue;
        }
        if (area[i] > chosen_area) {  // ties: the first found, in direction order
          chosen = k;
          chosen_area = area[i];
        }
      }
      if (chosen > 0) {
        at.add(v, chosen);
        ++attached;
        report.weak += round;
      } else {
        left.push_back(v);
      }
    }
    report.attached += attached;
    pending.swap(left);
    if (attached == 0) break;
  }
  }
  report.unattached = pending;
  return report;
}

}  // namespace interlock
