// gather_base.cpp — the base's stray cells to its neighbours, each move verified.
#include "stages/gather_base.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "interlock/verify_interlocking.h"
#include "stages/move_check.h"

namespace interlock::detail {

namespace {

int coord(const std::array<int, 3>& dims, CellIndex c, int a) {
  return a == 0 ? c % dims[0] : a == 1 ? (c / dims[0]) % dims[1] : c / (dims[0] * dims[1]);
}

}  // namespace

bool CellWindow::contains(const std::array<int, 3>& dims, CellIndex c) const {
  for (int a = 0; a < 3; ++a) {
    const int q = coord(dims, c, a);
    if (q < lo[size_t(a)] || q >= hi[size_t(a)]) return false;
  }
  return true;
}

namespace {

/// Calls visit(window) for every fitting window (fitting_windows' set, unsorted, with
/// repeats).
template <class Visit>
void visit_fitting_windows(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                           const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack,
                           Visit&& visit) {
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  const int64_t cells = int64_t(nx) * ny * nz;
  // Prefix sums of the mask: any window's count in O(1).
  const auto at = [&](int x, int y, int z) { return (size_t(z) * size_t(ny + 1) + size_t(y)) * size_t(nx + 1) + size_t(x); };
  std::vector<int64_t> sum(size_t(nx + 1) * size_t(ny + 1) * size_t(nz + 1), 0);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        sum[at(x + 1, y + 1, z + 1)] = int64_t(mask[size_t((int64_t(z) * ny + y) * nx + x)] != 0) +
                                       sum[at(x, y + 1, z + 1)] + sum[at(x + 1, y, z + 1)] + sum[at(x + 1, y + 1, z)] -
                                       sum[at(x, y, z + 1)] - sum[at(x, y + 1, z)] - sum[at(x + 1, y, z)] + sum[at(x, y, z)];
  const auto count = [&](const std::array<int, 3>& lo, const std::array<int, 3>& hi) {
    return sum[at(hi[0], hi[1], hi[2])] - sum[at(lo[0], hi[1], hi[2])] - sum[at(hi[0], lo[1], hi[2])] -
           sum[at(hi[0], hi[1], lo[2])] + sum[at(lo[0], lo[1], hi[2])] + sum[at(lo[0], hi[1], lo[2])] +
           sum[at(hi[0], lo[1], lo[2])] - sum[at(lo[0], lo[1], lo[2])];
  };
  // Per axis and slab, the extent of the cells' boxes (a cell's material, or what it brings
  // along, can reach past its voxel): a window's extent per axis is at most its slabs'.
  std::array<std::vector<double>, 3> slab_lo, slab_hi;
  for (int a = 0; a < 3; ++a) {
    slab_lo[size_t(a)].assign(size_t(dims[size_t(a)]), INFINITY);
    slab_hi[size_t(a)].assign(size_t(dims[size_t(a)]), -INFINITY);
  }
  for (int64_t c = 0; c < cells; ++c) {
    if (!mask[size_t(c)]) continue;
    const MaterialBox& b = boxes[size_t(c)];
    const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
    for (int a = 0; a < 3; ++a) {
      const size_t q = size_t(coord(dims, CellIndex(c), a));
      slab_lo[size_t(a)][q] = std::min(slab_lo[size_t(a)][q], lo[a]);
      slab_hi[size_t(a)][q] = std::max(slab_hi[size_t(a)][q], hi[a]);
    }
  }
  auto longest = [&](int a, int start, double w) {
    double lo = INFINITY, hi = -INFINITY;
    int end = start;
    for (int q = start; q < dims[size_t(a)]; ++q) {
      const double l = std::min(lo, slab_lo[size_t(a)][size_t(q)]), h = std::max(hi, slab_hi[size_t(a)][size_t(q)]);
      if (l < INFINITY && h - l > w) break;
      lo = l, hi = h, end = q + 1;
    }
    return end;
  };
  std::array<int, 3> order{0, 1, 2};
  // An order whose widths per axis an earlier one had gives the same windows again (all
  // six orders of a cube): skipped.
  std::vector<std::array<double, 3>> widths_done;
  do {
    std::array<double, 3> widths;
    for (int a = 0; a < 3; ++a) widths[size_t(a)] = limit[size_t(order[size_t(a)])] - slack;  // as fits_build_volume
    if (std::find(widths_done.begin(), widths_done.end(), widths) != widths_done.end()) continue;
    widths_done.push_back(widths);
    std::array<std::vector<int>, 3> end;
    for (int a = 0; a < 3; ++a)
      for (int q = 0; q < dims[size_t(a)]; ++q) end[size_t(a)].push_back(longest(a, q, widths[size_t(a)]));
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const std::array<int, 3> lo{x, y, z}, hi{end[0][size_t(x)], end[1][size_t(y)], end[2][size_t(z)]};
          if (hi[0] <= x || hi[1] <= y || hi[2] <= z) continue;
          if (const int64_t n = count(lo, hi); n > 0) visit(CellWindow{lo, hi, n});
        }
  } while (std::next_permutation(order.begin(), order.end()));
}

/// fitting_windows' order: most cells first, ties in a fixed order.
bool comes_before(const CellWindow& a, const CellWindow& b) {
  return a.count != b.count ? a.count > b.count : std::tie(a.lo, a.hi) < std::tie(b.lo, b.hi);
}

/// The first window of fitting_windows' order that `accept` takes, without sorting them
/// all; false when there is none.
template <class Accept>
bool first_fitting_window(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                          const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack,
                          Accept&& accept, CellWindow& w) {
  bool found = false;
  visit_fitting_windows(dims, mask, boxes, limit, slack, [&](const CellWindow& v) {
    if (!accept(v)) return;
    if (!found || comes_before(v, w)) w = v;
    found = true;
  });
  return found;
}

}  // namespace

std::vector<CellWindow> fitting_windows(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                                        const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit,
                                        double slack) {
  std::vector<CellWindow> all;
  visit_fitting_windows(dims, mask, boxes, limit, slack, [&](const CellWindow& w) { all.push_back(w); });
  std::sort(all.begin(), all.end(), comes_before);
  all.erase(std::unique(all.begin(), all.end(),
                        [](const CellWindow& a, const CellWindow& b) { return a.lo == b.lo && a.hi == b.hi; }),
            all.end());
  return all;
}

bool best_fitting_window(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                         const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack,
                         CellIndex keep, CellWindow& out) {
  return first_fitting_window(
      dims, mask, boxes, limit, slack, [&](const CellWindow& v) { return keep < 0 || v.contains(dims, keep); }, out);
}

int greedy_window_cover(const std::array<int, 3>& dims, std::vector<uint8_t> mask, const std::vector<MaterialBox>& boxes,
                        const std::array<double, 3>& limit, double slack, int at_most) {
  int windows = 0;
  while (windows <= at_most) {
    CellWindow w;
    if (!first_fitting_window(dims, mask, boxes, limit, slack, [](const CellWindow&) { return true; }, w))
      break;  // nothing left
    ++windows;
    for (int z = w.lo[2]; z < w.hi[2]; ++z)
      for (int y = w.lo[1]; y < w.hi[1]; ++y)
        for (int x = w.lo[0]; x < w.hi[0]; ++x) mask[size_t((int64_t(z) * dims[1] + y) * dims[0] + x)] = 0;
  }
  return windows;
}

namespace {

/// A cell of guillotine_window_cover's mask: its coordinates and its box's extent per axis.
struct SlabCell {
  std::array<int, 3> q;
  std::array<double, 3> lo, hi;  // lo > hi: an empty box
};

/// guillotine_window_cover's cut of the cells idx[begin, end) along axes[level] and deeper:
/// how many windows. Reorders that range of idx (a counting sort per level, in place).
int guillotine_split(const std::array<int, 3>& dims, const std::vector<SlabCell>& cells, std::vector<int32_t>& idx,
                     std::vector<int32_t>& scratch, size_t begin, size_t end, const std::array<int, 3>& axes,
                     const std::array<double, 3>& width, int level) {
  if (begin == end) return 0;
  if (level == 3) return 1;
  const size_t a = size_t(axes[size_t(level)]);
  const double w = width[a];
  // The cells in slab order (a counting sort along a), and each slab's extent along a.
  const size_t n = size_t(dims[a]);
  std::vector<size_t> start(n + 1, 0);
  std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
  for (size_t i = begin; i < end; ++i) {
    const SlabCell& c = cells[size_t(idx[i])];
    const size_t q = size_t(c.q[a]);
    ++start[q + 1];
    if (c.lo[a] > c.hi[a]) continue;
    lo[q] = std::min(lo[q], c.lo[a]);
    hi[q] = std::max(hi[q], c.hi[a]);
  }
  start[0] = begin;
  for (size_t q = 0; q < n; ++q) start[q + 1] += start[q];
  {
    std::vector<size_t> next(start.begin(), start.end() - 1);
    for (size_t i = begin; i < end; ++i) scratch[next[size_t(cells[size_t(idx[i])].q[a])]++] = idx[i];
    std::copy(scratch.begin() + std::ptrdiff_t(begin), scratch.begin() + std::ptrdiff_t(end),
              idx.begin() + std::ptrdiff_t(begin));
  }
  constexpr int kNone = 1 << 28;  // a slab too wide by itself: no cover
  int windows = 0;
  size_t group = 0;  // the open group's first slab
  double glo = INFINITY, ghi = -INFINITY;
  auto close = [&](size_t end_slab) {  // each term is at most kNone: the sum cannot overflow
    windows = std::min(kNone, windows + guillotine_split(dims, cells, idx, scratch, start[group], start[end_slab],
                                                         axes, width, level + 1));
  };
  for (size_t q = 0; q < n; ++q) {
    if (start[q + 1] == start[q]) continue;
    const double l = std::min(glo, lo[q]), h = std::max(ghi, hi[q]);
    if (l < INFINITY && h - l > w) {
      close(q);
      group = q;
      glo = lo[q], ghi = hi[q];
      if (glo < INFINITY && ghi - glo > w) return kNone;
    } else {
      glo = l, ghi = h;
    }
  }
  close(n);
  return windows;
}

}  // namespace

int guillotine_window_cover(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                            const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack) {
  std::vector<SlabCell> cells;
  for (size_t c = 0; c < mask.size(); ++c) {
    if (!mask[c]) continue;
    const MaterialBox& b = boxes[c];
    SlabCell s{{coord(dims, CellIndex(c), 0), coord(dims, CellIndex(c), 1), coord(dims, CellIndex(c), 2)},
               {b.lo.x, b.lo.y, b.lo.z},
               {b.hi.x, b.hi.y, b.hi.z}};
    if (b.empty()) s.lo = {1, 1, 1}, s.hi = {0, 0, 0};
    cells.push_back(s);
  }
  if (cells.empty()) return 0;
  std::vector<int32_t> idx(cells.size()), scratch(cells.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = int32_t(i);
  int best = 1 << 28;
  std::array<double, 3> lie = limit;  // which limit lies along x, y, z: each distinct order once
  std::sort(lie.begin(), lie.end());
  do {
    const std::array<double, 3> width{lie[0] - slack, lie[1] - slack, lie[2] - slack};
    std::array<int, 3> axes{0, 1, 2};  // the order of the cuts
    do best = std::min(best, guillotine_split(dims, cells, idx, scratch, 0, idx.size(), axes, width, 0));
    while (std::next_permutation(axes.begin(), axes.end()));
  } while (std::next_permutation(lie.begin(), lie.end()));
  return best;
}

bool gather_base(PartLayout& layout, PartId base, const std::vector<MaterialBox>& boxes, const GatherLimits& limits,
                 CellIndex keep) {
  const int64_t cells = layout.cell_count();
  std::vector<uint8_t> in_base(size_t(cells), 0);
  for (int64_t c = 0; c < cells; ++c) in_base[size_t(c)] = layout.labels[size_t(c)] == base;
  // The first of fitting_windows' order (that holds `keep`), without sorting them all.
  CellWindow w;
  const bool found = best_fitting_window(layout.dims, in_base, boxes, limits.limit, limits.slack, keep, w);
  // The window scan: prefix sums and six axis orders over the grid, about half a unit per
  // cell (as greedy_window_cover's windows).
  if (limits.clock) limits.clock->add(cells / 2);
  if (!found) return false;
  std::vector<CellIndex> out;
  for (int64_t c = 0; c < cells; ++c)
    if (in_base[size_t(c)] && !w.contains(layout.dims, CellIndex(c))) out.push_back(CellIndex(c));
  if (out.empty() || int64_t(out.size()) > limits.max_cells) return out.empty();
  std::vector<MaterialBox> part_box(size_t(layout.part_count) + 1);
  for (int64_t c = 0; c < cells; ++c) part_box[size_t(layout.labels[size_t(c)])].add(boxes[size_t(c)]);
  // Farthest from the window first: the base stays connected while it shrinks.
  auto distance = [&](CellIndex c) {
    int d = 0;
    for (int a = 0; a < 3; ++a) {
      const int q = coord(layout.dims, c, a);
      d += std::max(0, w.lo[size_t(a)] - q) + std::max(0, q + 1 - w.hi[size_t(a)]);
    }
    return d;
  };
  std::stable_sort(out.begin(), out.end(), [&](CellIndex a, CellIndex b) { return distance(a) > distance(b); });
  const std::vector<PartId> before = layout.labels;
  VerifyOptions verify;
  verify.group_size = limits.group_size;
  MoveCheck local;
  int64_t base_size = std::count(in_base.begin(), in_base.end(), uint8_t(1));
  for (int pass = 0; pass < 3 && !out.empty(); ++pass) {
    std::vector<CellIndex> left;
    for (CellIndex c : out) {
      bool moved = false;
      for (int e = 0; e < 6 && !moved; ++e) {
        const CellIndex q = layout.neighbour(c, e);
        if (q < 0) continue;
        const PartId to = layout.labels[size_t(q)];
        if (to == 0 || to == base) continue;
        MaterialBox b = part_box[size_t(to)];
        b.add(boxes[size_t(c)]);
        if (!fits_build_volume(b, limits.limit, limits.slack)) continue;
        layout.labels[size_t(c)] = to;
        // A verifier call costs about one unit per cell (BM_Verify: 0.125 ms on 2,197 cells
        // in 10 parts; a unit is 0.1 us). Counted so when MoveCheck answers first too: the
        // count, and with it every decision of the search, stays as it was.
        if (limits.clock) limits.clock->add(cells);
        if (!local.breaks(layout, c, base, to, base_size) && verify_interlocking(layout, verify).ok) {
          part_box[size_t(to)] = b;
          --base_size;
          moved = true;
        } else {
          layout.labels[size_t(c)] = base;
        }
      }
      if (!moved) left.push_back(c);
    }
    if (left.size() == out.size()) break;
    out = std::move(left);
  }
  if (!out.empty()) layout.labels = before;
  return out.empty();
}

}  // namespace interlock::detail
