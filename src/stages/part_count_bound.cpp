// part_count_bound.cpp — greedy sweeps for cells no two of which one part could hold.
#include "interlock/part_count_bound.h"

#include <algorithm>
#include <numeric>

namespace interlock {

std::vector<CellIndex> cells_pairwise_apart(const std::array<int, 3>& dims, const std::vector<MaterialBox>& material,
                                            const std::array<double, 3>& build_volume_mm, int at_most) {
  const int64_t cells = int64_t(dims[0]) * dims[1] * dims[2];
  if (!(build_volume_mm[0] > 0) || material.size() != size_t(cells)) return {};
  // Candidates: cells with material beside a cell without (or the grid's edge).
  std::vector<CellIndex> candidates;
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const int64_t c = (int64_t(z) * dims[1] + y) * dims[0] + x;
        if (material[size_t(c)].empty()) continue;
        bool outer = false;
        const int at[3] = {x, y, z};
        for (int a = 0; a < 3 && !outer; ++a)
          for (int s = -1; s <= 1 && !outer; s += 2) {
            const int v = at[a] + s;
            if (v < 0 || v >= dims[size_t(a)]) {
              outer = true;
              continue;
            }
            int64_t q = c;
            q += s * (a == 0 ? 1 : a == 1 ? int64_t(dims[0]) : int64_t(dims[0]) * dims[1]);
            outer = material[size_t(q)].empty();
          }
        if (outer) candidates.push_back(CellIndex(c));
      }
  const auto apart = [&](CellIndex a, CellIndex b) {
    MaterialBox u = material[size_t(a)];
    u.add(material[size_t(b)]);
    return !fits_build_volume(u, build_volume_mm);
  };
  std::vector<CellIndex> best;
  std::vector<double> key(candidates.size());
  std::vector<size_t> order(candidates.size());
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        for (size_t i = 0; i < candidates.size(); ++i) {
          const MaterialBox& b = material[size_t(candidates[i])];
          key[i] = dx * (b.lo.x + b.hi.x) + dy * (b.lo.y + b.hi.y) + dz * (b.lo.z + b.hi.z);
        }
        std::iota(order.begin(), order.end(), size_t(0));
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] > key[b]; });
        std::vector<CellIndex> chosen;
        for (size_t i : order) {
          const CellIndex c = candidates[i];
          bool all = true;
          for (size_t k = chosen.size(); k-- > 0 && all;) all = apart(c, chosen[k]);  // the latest first: likeliest to fit with it
          if (!all) continue;
          chosen.push_back(c);
          if (int(chosen.size()) > at_most) break;
        }
        if (chosen.size() > best.size()) best = std::move(chosen);
        if (int(best.size()) > at_most) return best;
      }
  return best;
}

}  // namespace interlock
