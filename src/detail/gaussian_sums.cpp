// gaussian_sums.cpp — the saliency's Gaussian-weighted averages, each pair weighed once
// (see gaussian_sums.h).
#include "detail/gaussian_sums.h"

#include <algorithm>
#include <cmath>

namespace interlock::detail {
namespace {

struct Sums {
  std::array<double, 8> num{}, den{};
  uint32_t count = 0;
};

/// The weights exp(-t / sigma_k^2) of the widths whose 2-sigma ball holds a point at
/// t = d^2 / (2 eps^2) (t < 2 sigma_k^2): those from `first` on (8: none).
int pair_weights(double t, std::array<double, 8>& w) {
  if (!(t < 288)) return 8;
  w[7] = std::exp(-t / 144);  // sigma 12
  if (!(t < 200)) return 7;
  w[6] = std::exp(-t / 100);  // sigma 10
  if (!(t < 128)) return 6;
  w[5] = std::exp(-t / 64);  // sigma 8
  if (!(t < 72)) return 5;
  const double e2 = w[7] * w[7];
  w[4] = e2 * e2;  // sigma 6: exp(-t / 144)^4
  if (!(t < 50)) return 4;
  const double f2 = w[6] * w[6];
  w[3] = f2 * f2;  // sigma 5: exp(-t / 100)^4
  if (!(t < 32)) return 3;
  w[2] = w[4] * w[4] * w[7];  // sigma 4: exp(-t / 144)^9
  if (!(t < 18)) return 2;
  const double e8 = w[4] * w[4];
  w[1] = e8 * e8;  // sigma 3: exp(-t / 144)^16
  if (!(t < 8)) return 1;
  const double e18 = w[2] * w[2];
  w[0] = e18 * e18;  // sigma 2: exp(-t / 144)^36
  return 0;
}

}  // namespace

GaussianSums gaussian_sums(const std::vector<Vec3>& points, const std::vector<double>& values, double eps,
                           const LoopRunner& loop) {
  GaussianSums out;
  const size_t n = points.size();
  out.g.assign(n, {});
  out.neighbours.assign(n, 0);
  if (n == 0 || !(eps > 0)) return out;
  const double reach = 2 * kSaliencySigmas.back() * eps, reach2 = reach * reach;
  const double inv_two_eps2 = 1.0 / (2 * eps * eps);

  // Cells at least `reach` wide (wider where the grid would be huge).
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  double cell = reach;
  std::array<int64_t, 3> dims{};
  for (;;) {  // counted in doubles first: no overflow whatever the points' spread
    double product = 1;
    for (int a = 0; a < 3; ++a) product *= std::floor((hi[a] - lo[a]) / cell) + 1;
    if (product <= double(int64_t(1) << 22)) break;
    cell *= 2;
  }
  for (int a = 0; a < 3; ++a) dims[size_t(a)] = int64_t(std::floor((hi[a] - lo[a]) / cell)) + 1;
  auto coord = [&](const Vec3& p, int a) {
    return std::clamp<int64_t>(int64_t(std::floor((p[a] - lo[a]) / cell)), 0, dims[size_t(a)] - 1);
  };
  const int64_t cells = dims[0] * dims[1] * dims[2];
  std::vector<int64_t> cell_of(n), start(size_t(cells) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    cell_of[i] = coord(points[i], 0) + dims[0] * (coord(points[i], 1) + dims[1] * coord(points[i], 2));
    ++start[size_t(cell_of[i]) + 1];
  }
  for (int64_t c = 0; c < cells; ++c) start[size_t(c) + 1] += start[size_t(c)];
  // The points in cell order (by index within a cell), and their sums.
  std::vector<uint32_t> order(n);
  {
    std::vector<int64_t> next(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i) order[size_t(next[size_t(cell_of[i])]++)] = uint32_t(i);
  }
  std::vector<Vec3> p(n);
  std::vector<double> c(n);
  std::vector<Sums> sums(n);
  for (size_t s = 0; s < n; ++s) {
    p[s] = points[order[s]];
    c[s] = values[order[s]];
    sums[s].num.fill(c[s]);  // the point itself, at distance 0
    sums[s].den.fill(1.0);
    sums[s].count = 1;
  }
  auto add_pair = [&](size_t a, size_t b) {
    const Vec3 d = p[a] - p[b];
    const double d2 = dot(d, d);
    if (!(d2 < reach2)) return;
    std::array<double, 8> w;
    const int first = pair_weights(d2 * inv_two_eps2, w);
    Sums& sa = sums[a];
    Sums& sb = sums[b];
    for (int k = first; k < 8; ++k) {
      sa.num[size_t(k)] += w[size_t(k)] * c[b];
      sa.den[size_t(k)] += w[size_t(k)];
      sb.num[size_t(k)] += w[size_t(k)] * c[a];
      sb.den[size_t(k)] += w[size_t(k)];
    }
    ++sa.count;
    ++sb.count;
  };
  // Half of the 26 neighbour offsets: each pair of cells once.
  std::vector<std::array<int, 3>> forward;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)))) forward.push_back({dx, dy, dz});
  for (int cls = 0; cls < 27; ++cls) {
    std::vector<int64_t> occupied;  // this class's cells that hold points
    for (int64_t z = cls / 9; z < dims[2]; z += 3)
      for (int64_t y = (cls / 3) % 3; y < dims[1]; y += 3)
        for (int64_t x = cls % 3; x < dims[0]; x += 3) {
          const int64_t id = x + dims[0] * (y + dims[1] * z);
          if (start[size_t(id) + 1] > start[size_t(id)]) occupied.push_back(id);
        }
    loop(occupied.size(), [&](size_t t) {
      const int64_t id = occupied[t];
      const int64_t x = id % dims[0], y = (id / dims[0]) % dims[1], z = id / (dims[0] * dims[1]);
      const size_t b0 = size_t(start[size_t(id)]), b1 = size_t(start[size_t(id) + 1]);
      for (size_t a = b0; a < b1; ++a)
        for (size_t b = a + 1; b < b1; ++b) add_pair(a, b);
      for (const auto& d : forward) {
        const int64_t qx = x + d[0], qy = y + d[1], qz = z + d[2];
        if (qx < 0 || qy < 0 || qz < 0 || qx >= dims[0] || qy >= dims[1] || qz >= dims[2]) continue;
        const int64_t q = qx + dims[0] * (qy + dims[1] * qz);
        const size_t e0 = size_t(start[size_t(q)]), e1 = size_t(start[size_t(q) + 1]);
        for (size_t a = b0; a < b1; ++a)
          for (size_t b = e0; b < e1; ++b) add_pair(a, b);
      }
    });
  }
  for (size_t s = 0; s < n; ++s) {
    const size_t i = order[s];
    for (size_t k = 0; k < 8; ++k) out.g[i][k] = sums[s].den[k] > 0 ? sums[s].num[k] / sums[s].den[k] : 0.0;
    out.neighbours[i] = sums[s].count;
  }
  return out;
}

}  // namespace interlock::detail
