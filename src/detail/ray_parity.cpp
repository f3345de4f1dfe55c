#include "detail/ray_parity.h"

#include <algorithm>
#include <cmath>

namespace interlock::detail {
namespace {

__extension__ typedef __int128 i128;  // exact orientation of 2^40-bounded coordinates
constexpr int kFixedBits = 20;  // sub-sample resolution: 2^-20 of a sample spacing
constexpr int64_t kOne = int64_t(1) << kFixedBits;

struct P2 {
  int64_t x, y;
};

i128 orient(P2 a, P2 b, P2 p) {
  return i128(b.x - a.x) * i128(p.y - a.y) - i128(b.y - a.y) * i128(p.x - a.x);
}

/// The perturbed point (p.x + e, p.y + e^2) is strictly left of a->b when orient == 0.
bool tie_inside(P2 a, P2 b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return dy < 0 || (dy == 0 && dx > 0);
}

bool covers(P2 a, P2 b, i128 e) { return e > 0 || (e == 0 && tie_inside(a, b)); }

struct Crossing {
  int64_t column;  // within the block
  double z;
  int8_t weight;   // +1 entering (face looks down), -1 leaving
  bool horizontal; // the face is exactly horizontal: z is exact
  bool operator<(const Crossing& o) const { return column != o.column ? column < o.column : z < o.z; }
};

struct OnInterval {
  int64_t column;
  double z0, z1;
};

int64_t ceil_div(int64_t a, int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }
int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

std::vector<SampleState> sample_lattice_block(const TriMesh& mesh, const std::vector<int32_t>* triangles,
                                              const GridSpec& spec, const LatticeBlock& block) {
  const double s = spec.sample_spacing();
  const double scale = double(kOne) / s;
  auto fixed = [&](const Vec3& p) {
    return P2{std::llround((p.x - spec.origin.x) * scale), std::llround((p.y - spec.origin.y) * scale)};
  };
  const int64_t ni = block.i[1] - block.i[0] + 1, nj = block.j[1] - block.j[0] + 1;
  const int64_t nk = block.k[1] - block.k[0] + 1;
  std::vector<Crossing> crossings;
  std::vector<OnInterval> on_intervals;

  // A point's state counts the crossings at or below it: a face wholly above the block's
  // top point (by a margin over the rounding of its interpolated z) cannot change any of
  // the block's points. Nor, on a closed surface, does one wholly below it: along every
  // column the crossings' weights sum to 0, so those below sum to minus the others, and
  // each column starts from that. Eq. (1)'s resampling of one voxel lists the faces of its
  // whole column: the side with more of them is left out.
  const double top = spec.origin.z + double(block.k[1]) * s, bottom = spec.origin.z + double(block.k[0]) * s;
  const double above = top + 1e-9 * (std::abs(top) + s), below = bottom - 1e-9 * (std::abs(bottom) + s);
  auto side = [&](int32_t f) {  // +1 wholly above the block, -1 wholly below, else 0
    const auto& t = mesh.triangles[size_t(f)];
    const double za = mesh.vertices[size_t(t[0])].z, zb = mesh.vertices[size_t(t[1])].z, zc = mesh.vertices[size_t(t[2])].z;
    return za > above && zb > above && zc > above ? 1 : za < below && zb < below && zc < below ? -1 : 0;
  };
  int skip = 1;  // the side left out
  if (triangles) {
    int64_t balance = 0;
    for (int32_t f : *triangles) balance += side(f);
    if (balance < 0) skip = -1;
  }
  auto visit = [&](int32_t f) {
    if (triangles && side(f) == skip) return;  // the whole lattice has no side to leave out
    const auto& t = mesh.triangles[size_t(f)];
    const Vec3 &A = mesh.vertices[size_t(t[0])], &B = mesh.vertices[size_t(t[1])], &C = mesh.vertices[size_t(t[2])];
    P2 a = fixed(A), b = fixed(B), c = fixed(C);
    double za = A.z, zb = B.z, zc = C.z;
    const i128 area = orient(a, b, c);
    const int64_t min_x = std::min({a.x, b.x, c.x}), max_x = std::max({a.x, b.x, c.x});
    const int64_t min_y = std::min({a.y, b.y, c.y}), max_y = std::max({a.y, b.y, c.y});
    const int64_t i_lo = std::max(block.i[0], ceil_div(min_x, kOne)), i_hi = std::min(block.i[1], floor_div(max_x, kOne));
    const int64_t j_lo = std::max(block.j[0], ceil_div(min_y, kOne)), j_hi = std::min(block.j[1], floor_div(max_y, kOne));
    if (i_lo > i_hi || j_lo > j_hi) return;
    if (area == 0) {
      // A vertical face: no crossing for the perturbed ray, but lattice points lying in it
      // are on the surface.
      for (int64_t j = j_lo; j <= j_hi; ++j)
        for (int64_t i = i_lo; i <= i_hi; ++i) {
          const P2 p{i * kOne, j * kOne};
          const P2 v[3] = {a, b, c};
          const double z[3] = {za, zb, zc};
          double lo = INFINITY, hi = -INFINITY;
          for (int e = 0; e < 3; ++e) {
            const P2 u = v[e], w = v[(e + 1) % 3];
            if (orient(u, w, p) != 0) continue;
            const i128 dx = w.x - u.x, dy = w.y - u.y;
            const i128 len2 = dx * dx + dy * dy;
            if (len2 == 0) {
              if (u.x == p.x && u.y == p.y) {
                lo = std::min({lo, z[e], z[(e + 1) % 3]});
                hi = std::max({hi, z[e], z[(e + 1) % 3]});
              }
              continue;
            }
            const i128 dot = i128(p.x - u.x) * dx + i128(p.y - u.y) * dy;
            if (dot < 0 || dot > len2) continue;
            const double tt = double(dot) / double(len2);
            const double zz = z[e] + tt * (z[(e + 1) % 3] - z[e]);
            lo = std::min(lo, zz);
            hi = std::max(hi, zz);
          }
          if (lo <= hi) on_intervals.push_back({(j - block.j[0]) * ni + (i - block.i[0]), lo, hi});
        }
      return;
    }
    int8_t weight = -1;  // counter-clockwise seen from +z: the face looks up, the ray leaves
    if (area < 0) {
      std::swap(b, c);
      std::swap(zb, zc);
      weight = 1;
    }
    const bool horizontal = za == zb && zb == zc;
    for (int64_t j = j_lo; j <= j_hi; ++j)
      for (int64_t i = i_lo; i <= i_hi; ++i) {
        const P2 p{i * kOne, j * kOne};
        const i128 e0 = orient(b, c, p), e1 = orient(c, a, p), e2 = orient(a, b, p);
        if (!covers(b, c, e0) || !covers(c, a, e1) || !covers(a, b, e2)) continue;
        double z = za;
        if (!horizontal) {
          const long double sum = (long double)(e0) + (long double)(e1) + (long double)(e2);
          z = double(((long double)(e0) * za + (long double)(e1) * zb + (long double)(e2) * zc) / sum);
        }
        crossings.push_back({(j - block.j[0]) * ni + (i - block.i[0]), z, weight, horizontal});
      }
  };
  if (triangles) {
    for (int32_t f : *triangles) visit(f);
  } else {
    for (size_t f = 0; f < mesh.triangles.size(); ++f) visit(int32_t(f));
  }
  std::sort(crossings.begin(), crossings.end());

  std::vector<SampleState> out(size_t(ni * nj * nk), SampleState::Outside);
  const double oz = spec.origin.z;
  // Lattice point k of a column lies at z(k); the crossings at or below it give its
  // winding. Between two crossings the state stays the same: each crossing's first point
  // (the lowest k with crossing z <= z(k), found from a division and settled by the same
  // comparison) ends a run, so only the points where crossings land are compared.
  const int64_t plane = nj * ni;
  auto z_of = [&](int64_t k) { return oz + double(block.k[0] + k) * s; };
  auto first_point_above = [&](double cz, int64_t from) {  // lowest k >= from with cz <= z(k), or nk
    const double guess = std::ceil((cz - oz) / s) - double(block.k[0]);
    int64_t k = guess > double(nk) ? nk : std::max<int64_t>(from, int64_t(std::max(guess, 0.0)));
    while (k > from && cz <= z_of(k - 1)) --k;
    while (k < nk && cz > z_of(k)) ++k;
    return k;
  };
  size_t c = 0;
  for (int64_t col = 0; col < ni * nj; ++col) {
    while (c < crossings.size() && crossings[c].column < col) ++c;
    int winding = 0;
    if (skip < 0)
      for (size_t q = c; q < crossings.size() && crossings[q].column == col; ++q) winding -= crossings[q].weight;
    int64_t k = 0;
    while (k < nk) {
      const bool more = c < crossings.size() && crossings[c].column == col;
      const int64_t until = more ? first_point_above(crossings[c].z, k) : nk;
      if (winding > 0)
        for (int64_t q = k; q < until; ++q) out[size_t(q * plane + col)] = SampleState::Inside;
      k = until;
      if (k >= nk) break;
      const double z = z_of(k);
      bool on = false;
      while (c < crossings.size() && crossings[c].column == col && crossings[c].z <= z) {
        winding += crossings[c].weight;
        on = on || (crossings[c].horizontal && crossings[c].z == z);
        ++c;
      }
      out[size_t(k * plane + col)] = on ? SampleState::OnSurface : (winding > 0 ? SampleState::Inside : SampleState::Outside);
      ++k;
    }
  }
  for (const OnInterval& iv : on_intervals) {
    for (int64_t k = 0; k < nk; ++k) {
      const double z = oz + double(block.k[0] + k) * s;
      if (z >= iv.z0 && z <= iv.z1) out[size_t(k * nj * ni + iv.column)] = SampleState::OnSurface;
    }
  }
  return out;
}

}  // namespace interlock::detail
