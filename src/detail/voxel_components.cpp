#include "detail/voxel_components.h"

#include <algorithm>

namespace interlock::detail {

namespace {

/// The whole runs of `m` (one row of points, bit x = point x) that bits of `x` lie in.
inline uint32_t fill_runs(uint32_t x, uint32_t m) {
  for (;;) {
    const uint32_t y = (x | (x << 1) | (x >> 1)) & m;
    if (y == x) return x;
    x = y;
  }
}

}  // namespace

int label_components(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label) {
  label.assign(solid.size(), -1);
  // Each of the n^2 rows (fixed y and z) of the block as a bit mask over x: a component is
  // flooded a row at a time (whole runs within a row, then into the four neighbouring
  // rows), sweeping up and down until it stops growing. Components are taken from the
  // lowest unlabelled point, as a breadth-first search in index order would: the labels
  // are the same. On Table 1's grids (K = 8) most of voxelization's and of Eq. (1)'s
  // resampling time was this labelling, one point at a time.
  if (n < 1 || n > 32) return label_components_by_points(solid, n, label);
  const int rows = n * n;
  thread_local std::vector<uint32_t> left, comp;
  left.assign(size_t(rows), 0);
  for (int r = 0; r < rows; ++r) {
    uint32_t m = 0;
    for (int x = 0; x < n; ++x) m |= uint32_t(solid[size_t(r * n + x)] != 0) << x;
    left[size_t(r)] = m;
  }
  comp.assign(size_t(rows), 0);
  int count = 0;
  for (int r0 = 0; r0 < rows; ++r0) {
    while (left[size_t(r0)]) {
      // Rows below r0 are labelled already: the component lies in rows r0 and above.
      const uint32_t seed = left[size_t(r0)] & (~left[size_t(r0)] + 1);
      comp[size_t(r0)] = fill_runs(seed, left[size_t(r0)]);
      int top = r0;  // the highest row the component reached
      auto grow = [&](int r) {
        const int y = r % n, z = r / n;
        uint32_t nb = comp[size_t(r)];
        if (y > 0) nb |= comp[size_t(r - 1)];
        if (y + 1 < n) nb |= comp[size_t(r + 1)];
        if (z > 0) nb |= comp[size_t(r - n)];
        if (z + 1 < n) nb |= comp[size_t(r + n)];
        nb &= left[size_t(r)];
        if (nb == comp[size_t(r)]) return false;
        comp[size_t(r)] = fill_runs(nb, left[size_t(r)]);
        top = std::max(top, r);
        return true;
      };
      for (bool changed = true; changed;) {
        changed = false;
        for (int r = r0; r < rows && r <= top + n; ++r) changed = grow(r) || changed;
        for (int r = std::min(rows - 1, top + n); r >= r0; --r) changed = grow(r) || changed;
      }
      for (int r = r0; r <= top; ++r) {
        for (uint32_t b = comp[size_t(r)]; b; b &= b - 1) label[size_t(r * n + __builtin_ctz(b))] = count;
        left[size_t(r)] &= ~comp[size_t(r)];
        comp[size_t(r)] = 0;
      }
      ++count;
    }
  }
  return count;
}

int label_components_by_points(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label) {
  label.assign(solid.size(), -1);
  std::vector<int32_t> queue;
  int count = 0;
  for (size_t start = 0; start < solid.size(); ++start) {
    if (!solid[start] || label[start] >= 0) continue;
    label[start] = count;
    queue.clear();
    queue.push_back(int32_t(start));
    for (size_t h = 0; h < queue.size(); ++h) {
      const int32_t p = queue[h];
      const int a = p % n, b = (p / n) % n, c = p / (n * n);
      const int nb[6][3] = {{a + 1, b, c}, {a - 1, b, c}, {a, b + 1, c}, {a, b - 1, c}, {a, b, c + 1}, {a, b, c - 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n || q[2] < 0 || q[2] >= n) continue;
        const size_t qi = size_t((q[2] * n + q[1]) * n + q[0]);
        if (solid[qi] && label[qi] < 0) {
          label[qi] = count;
          queue.push_back(int32_t(qi));
        }
      }
    }
    ++count;
  }
  return count;
}

std::vector<int32_t> label_regions(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask) {
  const int64_t cells = int64_t(dims[0]) * dims[1] * dims[2];
  std::vector<int32_t> comp(size_t(cells), -1);
  std::vector<CellIndex> queue;
  int32_t count = 0;
  for (int64_t c0 = 0; c0 < cells; ++c0) {
    if (!mask[size_t(c0)] || comp[size_t(c0)] >= 0) continue;
    const int32_t id = count++;
    queue.assign(1, CellIndex(c0));
    comp[size_t(c0)] = id;
    for (size_t h = 0; h < queue.size(); ++h) {
      const CellIndex c = queue[h];
      const int q[3] = {c % dims[0], (c / dims[0]) % dims[1], c / (dims[0] * dims[1])};
      for (int d = 0; d < 6; ++d) {
        int r[3] = {q[0], q[1], q[2]};
        r[d >> 1] += (d & 1) ? -1 : 1;
        if (r[d >> 1] < 0 || r[d >> 1] >= dims[size_t(d >> 1)]) continue;
        const CellIndex n = (r[2] * dims[1] + r[1]) * dims[0] + r[0];
        if (mask[size_t(n)] && comp[size_t(n)] < 0) {
          comp[size_t(n)] = id;
          queue.push_back(n);
        }
      }
    }
  }
  return comp;
}

/// The largest face-connected component of `mask` (ties: the first found).
std::vector<uint8_t> largest_component(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask) {
  const std::vector<int32_t> comp = label_regions(dims, mask);
  std::vector<int64_t> sizes;
  for (int32_t id : comp)
    if (id >= 0) {
      if (size_t(id) >= sizes.size()) sizes.resize(size_t(id) + 1, 0);
      ++sizes[size_t(id)];
    }
  std::vector<uint8_t> out(comp.size(), 0);
  if (sizes.empty()) return out;
  const int32_t best = int32_t(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (size_t c = 0; c < comp.size(); ++c) out[c] = comp[c] == best;
  return out;
}

std::vector<float> accessibility(const std::array<int, 3>& dims, const std::vector<uint8_t>& cells) {
  const int64_t n = int64_t(dims[0]) * dims[1] * dims[2];
  auto neighbour = [&](int64_t c, int d) -> int64_t {
    int q[3] = {int(c % dims[0]), int((c / dims[0]) % dims[1]), int(c / (int64_t(dims[0]) * dims[1]))};
    q[d >> 1] += (d & 1) ? -1 : 1;
    if (q[d >> 1] < 0 || q[d >> 1] >= dims[size_t(d >> 1)]) return -1;
    return (int64_t(q[2]) * dims[1] + q[1]) * dims[0] + q[0];
  };
  auto in = [&](int64_t c) { return c >= 0 && cells[size_t(c)]; };
  std::vector<float> acc(size_t(n), 0.0f), next(size_t(n), 0.0f);
  for (int64_t c = 0; c < n; ++c) {
    if (!in(c)) continue;
    int count = 0;
    for (int d = 0; d < 6; ++d) count += in(neighbour(c, d));
    acc[size_t(c)] = float(count);
  }
  float weight = 1.0f;
  for (int j = 1; j <= 3; ++j) {
    weight *= 0.1f;
    for (int64_t c = 0; c < n; ++c) {
      if (!in(c)) continue;
      float sum = 0;
      for (int d = 0; d < 6; ++d) {
        const int64_t q = neighbour(c, d);
        if (in(q)) sum += acc[size_t(q)];
      }
      next[size_t(c)] = acc[size_t(c)] + weight * sum;
    }
    for (int64_t c = 0; c < n; ++c)
      if (in(c)) acc[size_t(c)] = next[size_t(c)];
  }
  return acc;
}

}  // namespace interlock::detail
