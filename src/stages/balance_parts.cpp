// balance_parts.cpp — voxel moves between neighbouring parts, each checked by the verifier.
#include "stages/balance_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace interlock {

double size_ratio(const PartLayout& layout) {
  std::vector<int64_t> size(size_t(layout.part_count) + 1, 0);
  for (PartId l : layout.labels) ++size[size_t(l)];
  const auto [lo, hi] = std::minmax_element(size.begin() + 1, size.end());
  return *lo > 0 ? double(*hi) / double(*lo) : INFINITY;
}

namespace detail {

namespace {

std::vector<int64_t> part_sizes(const PartLayout& layout) {
  std::vector<int64_t> size(size_t(layout.part_count) + 1, 0);
  for (PartId l : layout.labels) ++size[size_t(l)];
  return size;
}

}  // namespace

BalanceStats balance_parts(PartLayout& layout, const VerifyOptions& verify, double tolerance, Rng& rng,
                           int64_t max_trials) {
  BalanceStats stats;
  stats.ratio_before = size_ratio(layout);
  const int n = layout.part_count;
  std::vector<int64_t> size = part_sizes(layout);
  int64_t total = 0;
  for (int k = 1; k <= n; ++k) total += size[size_t(k)];
  const double mean = double(total) / n;
  const int64_t hi = int64_t(std::floor(mean * (1 + tolerance))), lo = int64_t(std::ceil(mean * (1 - tolerance)));
  struct Move {
    CellIndex cell;
    PartId to;
    double key;
  };
  std::vector<Move> moves;
  MoveCheck local;
  while (stats.trials < max_trials) {
    // Every voxel of an oversized part next to a smaller part, and every voxel next to an
    // undersized part in a larger one; the largest size gap first.
    moves.clear();
    for (CellIndex c = 0; c < CellIndex(layout.labels.size()); ++c) {
      const PartId a = layout.labels[size_t(c)];
      if (a == 0) continue;
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = layout.neighbour(c, d);
        if (q < 0) continue;
        const PartId b = layout.labels[size_t(q)];
        if (b == 0 || b == a || size[size_t(a)] <= size[size_t(b)] + 1) continue;
        if (size[size_t(a)] <= hi && size[size_t(b)] >= lo) continue;
        moves.push_back({c, b, -double(size[size_t(a)] - size[size_t(b)]) + rng.uniform()});
      }
    }
    if (moves.empty()) break;
    std::sort(moves.begin(), moves.end(), [](const Move& x, const Move& y) { return x.key < y.key; });
    // Several moves per list: a move is tried while it still evens two sizes out.
    bool moved = false;
    for (const Move& m : moves) {
      if (stats.trials >= max_trials) break;
      const PartId from = layout.labels[size_t(m.cell)];
      if (from == m.to || size[size_t(from)] <= size[size_t(m.to)] + 1) continue;
      if (size[size_t(from)] <= hi && size[size_t(m.to)] >= lo) continue;
      layout.labels[size_t(m.cell)] = m.to;
      ++stats.trials;
      if (!local.breaks(layout, m.cell, from, m.to, size[size_t(from)]) &&
          verify_interlocking(layout, verify).ok) {
        --size[size_t(from)];
        ++size[size_t(m.to)];
        ++stats.moves;
        moved = true;
        continue;
      }
      layout.labels[size_t(m.cell)] = from;
    }
    if (!moved) break;
  }
  stats.ratio_after = size_ratio(layout);
  return stats;
}

}  // namespace detail
}  // namespace interlock
