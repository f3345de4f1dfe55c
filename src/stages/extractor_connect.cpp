// extractor_connect.cpp — the extraction's connectivity tests: whether removing cells
// keeps the remainder one region (a local 3x3x3 test, then lockstep searches from the
// cell's neighbours), whether a piece is one region, and what a piece cuts off.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "stages/extractor.h"

namespace interlock::detail {

int Extractor::remaining_neighbours(CellIndex c, const std::vector<uint8_t>& removed, CellIndex out[6]) const {
  int count = 0;
  for (int d = 0; d < 6; ++d) {
    const CellIndex q = step(c, d);
    if (in_r(q) && !removed[size_t(q)]) out[count++] = q;
  }
  return count;
}

int Extractor::locally_connected_without(CellIndex c, const std::vector<uint8_t>& removed) {
  // The cell's remaining face neighbours must be joined to each other through remainder
  // cells that are not removed. Checked inside the 3x3x3 block around the cell only.
  // The block's cells as bits, index (z+1)*9 + (y+1)*3 + (x+1); a face neighbour along d
  // is bit 13 + kFaceBit[d].
  static constexpr int kFaceBit[6] = {1, -1, 3, -3, 9, -9};
  uint32_t targets = 0;
  int count = 0;
  for (int d = 0; d < 6; ++d) {
    const CellIndex q = step(c, d);
    if (in_r(q) && !removed[size_t(q)]) {
      targets |= 1u << (13 + kFaceBit[d]);
      ++count;
    }
  }
  clock_->add(4);
  if (count <= 1) return 1;
  // Constant-time first: are the neighbours joined inside the block? Its live cells
  // (those of the grid: block_[c]), flooded from the first neighbour.
  uint32_t alive = 0;
  for (uint32_t in = block_[size_t(c)]; in; in &= in - 1) {
    const int i = __builtin_ctz(in);
    const CellIndex q = c + block_offset_[size_t(i)];
    if (in_r(q) && !removed[size_t(q)]) alive |= 1u << i;
  }
  // Face neighbours within the block, per bit.
  static const std::array<uint32_t, 27> kNeighbours = [] {
    std::array<uint32_t, 27> nb{};
    for (int i = 0; i < 27; ++i) {
      const int x = i % 3, y = (i / 3) % 3, z = i / 9;
      if (x > 0) nb[size_t(i)] |= 1u << (i - 1);
      if (x < 2) nb[size_t(i)] |= 1u << (i + 1);
      if (y > 0) nb[size_t(i)] |= 1u << (i - 3);
      if (y < 2) nb[size_t(i)] |= 1u << (i + 3);
      if (z > 0) nb[size_t(i)] |= 1u << (i - 9);
      if (z < 2) nb[size_t(i)] |= 1u << (i + 9);
    }
    return nb;
  }();
  uint32_t seen = targets & (~targets + 1), frontier = seen;  // the first neighbour (lowest bit)
  while (frontier) {
    const int i = __builtin_ctz(frontier);
    frontier &= frontier - 1;
    const uint32_t add = kNeighbours[size_t(i)] & alive & ~seen;
    seen |= add;
    frontier |= add;
  }
  if ((seen & targets) == targets) return 1;
  return -1;  // joined, if at all, outside the block: the caller asks neighbours_joined()
}

bool Extractor::neighbours_joined(CellIndex c, const std::vector<uint8_t>& removed) {
  // Lockstep BFS from each remaining neighbour of c through remainder cells that are not
  // removed; regions that meet are merged. Joined once one region remains; cut as soon
  // as a region runs out of cells alone (it is then a closed component). The cost is that
  // of the smallest region or of the detour, not of the whole remainder.
  CellIndex start[6];
  const int k = remaining_neighbours(c, removed, start);
  if (k <= 1) return true;
  int parent[6];
  for (int i = 0; i < k; ++i) parent[i] = i;
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  int groups = k;
  owner_.resize(size_t(cells_));
  int64_t visited = 0;  // counted on the search clock at either exit
  const uint32_t st = next_stamp();
  std::array<std::vector<CellIndex>, 6>& queue = join_queue_;  // kept: no allocation per call
  for (std::vector<CellIndex>& q : queue) q.clear();
  size_t head[6] = {};
  for (int i = 0; i < k; ++i) {
    queue[i].push_back(start[i]);
    if (stamp_[size_t(start[i])] == st) {  // two neighbours cannot coincide; kept for safety
      const int a = find(i), b = find(owner_[size_t(start[i])]);
      if (a != b) parent[a] = b, --groups;
    }
    stamp_[size_t(start[i])] = st;
    owner_[size_t(start[i])] = int8_t(i);
  }
  while (groups > 1) {
    for (int i = 0; i < k && groups > 1; ++i) {
      if (head[i] >= queue[i].size()) {
        // Region i is exhausted: if its group has no other live region, it is closed.
        bool live = false;
        for (int j = 0; j < k && !live; ++j) live = j != i && find(j) == find(i) && head[j] < queue[j].size();
        if (!live) {
          clock_->add(visited);
          return false;
        }
        continue;
      }
      const CellIndex x = queue[i][head[i]++];
      ++visited;
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = step(x, d);
        if (!in_r(q) || removed[size_t(q)] || q == c) continue;
        if (stamp_[size_t(q)] == st) {
          const int a = find(i), b = find(owner_[size_t(q)]);
          if (a != b) {
            parent[a] = b;
            --groups;
          }
          continue;
        }
        stamp_[size_t(q)] = st;
        owner_[size_t(q)] = int8_t(i);
        queue[i].push_back(q);
      }
    }
  }
  clock_->add(visited);
  return true;
}

bool Extractor::removal_keeps_remainder_connected(const std::vector<CellIndex>& cells, std::vector<uint8_t>& in_set) {
  // Remove the cells one by one; each removal keeps the remainder connected when the
  // cell's remaining neighbours stay joined (the remainder is connected before).
  for (size_t i = 0; i < cells.size(); ++i) {
    const CellIndex c = cells[i];
    in_set[size_t(c)] = 1;
    if (locally_connected_without(c, in_set) == 1 || neighbours_joined(c, in_set)) continue;
    for (size_t j = 0; j <= i; ++j) in_set[size_t(cells[j])] = 0;
    return false;
  }
  return true;
}

bool Extractor::remainder_connected(const std::vector<uint8_t>& in_set) {
  CellIndex start = -1;
  int64_t total = 0;
  for (int64_t c = 0; c < cells_; ++c)
    if (in_r(CellIndex(c)) && !in_set[size_t(c)]) {
      ++total;
      if (start < 0) start = CellIndex(c);
    }
  return start >= 0 && reach(start, [&](CellIndex q) { return in_r(q) && !in_set[size_t(q)]; }) == total;
}

bool Extractor::absorb_cut_off(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, int d, int64_t max_size) {
  // The regions of what the piece leaves of the remainder, each as its lowest cell and its
  // size (kept: no allocation per call).
  std::vector<std::pair<CellIndex, int64_t>>& regions = regions_;
  std::vector<CellIndex>& queue = region_queue_;
  // The region of `start` in breadth-first order into `queue` (counted); its lowest cell.
  auto flood = [&](CellIndex start) {
    const uint32_t s = next_stamp();
    queue.assign(1, start);
    stamp_[size_t(start)] = s;
    CellIndex lowest = start;
    for (size_t h = 0; h < queue.size(); ++h)
      for (int e = 0; e < 6; ++e) {
        const CellIndex q = step(queue[h], e);
        if (in_r(q) && !in_piece[size_t(q)] && stamp_[size_t(q)] != s) {
          stamp_[size_t(q)] = s;
          queue.push_back(q);
          lowest = std::min(lowest, q);
        }
      }
    clock_->add(int64_t(queue.size()));
    return lowest;
  };
  for (int round = 0; round < 4; ++round) {
    // The largest region stays the remainder. The remainder is one region, so each of them
    // touches the piece: they are searched from the piece's remainder neighbours, not from
    // a scan of the grid (most of this function's time on Table 1's grids), and then taken
    // in the order of their lowest cells, which is the order a scan would meet them in:
    // the kept region and the growth are the same, and so is the counted work.
    regions.clear();
    // A cell was seen when its stamp lies in [s0, now]: no wrap of the stamps may fall
    // inside this search (each region takes one), so wrap them now if one could.
    if (stamp_value_ > UINT32_MAX - uint32_t(cells_) - 1) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      stamp_value_ = 0;
    }
    const uint32_t s0 = stamp_value_ + 1;
    for (CellIndex c : piece)
      for (int e = 0; e < 6; ++e) {
        const CellIndex start = step(c, e);
        if (!in_r(start) || in_piece[size_t(start)] || (stamp_[size_t(start)] >= s0 && stamp_[size_t(start)] <= stamp_value_))
          continue;
        const CellIndex lowest = flood(start);
        regions.push_back({lowest, int64_t(queue.size())});
      }
    if (regions.size() <= 1) return !regions.empty();
    std::sort(regions.begin(), regions.end());
    size_t keep = 0;  // the first of the largest
    for (size_t k = 1; k < regions.size(); ++k)
      if (regions[k].second > regions[keep].second) keep = k;
    std::vector<CellIndex> grown;
    for (size_t k = 0; k < regions.size(); ++k) {
      if (k == keep) continue;
      flood(regions[k].first);
      for (CellIndex q : queue) {
        in_piece[size_t(q)] = 1;
        grown.push_back(q);
      }
    }
    close_under_rays(grown, in_piece, d);
    piece.insert(piece.end(), grown.begin(), grown.end());
    if (int64_t(piece.size()) > max_size) return false;
  }
  return false;
}

int64_t Extractor::stranded_cells(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece, int d) {
  const std::vector<uint8_t>* later = o_.attached_later;
  if (!later || later->size() != size_t(cells_) || d < 0) return 0;
  swept_.resize(size_t(cells_), 0);
  // The sweep: every cell ahead of a piece cell along d up to the next piece cell (ahead of
  // the rear-most cell of each column), walked once per column run.
  std::vector<CellIndex>& sweep = sweep_;  // kept: no allocation per call
  sweep.clear();
  int64_t steps = 0;
  for (CellIndex c : piece)
    for (CellIndex q = step(c, d); q >= 0 && !in_piece[size_t(q)]; q = step(q, d)) {
      ++steps;
      if ((*later)[size_t(q)] && !swept_[size_t(q)]) {
        swept_[size_t(q)] = 1;
        sweep.push_back(q);
      }
    }
  // Joined: next to the piece or an earlier piece, or to a joined sweep cell.
  std::vector<CellIndex>& queue = sweep_queue_;
  queue.clear();
  for (CellIndex q : sweep)
    for (int e = 0; e < 6; ++e) {
      const CellIndex w = step(q, e);
      if (w >= 0 && (in_piece[size_t(w)] || label_[size_t(w)] > 0)) {
        swept_[size_t(q)] = 2;
        queue.push_back(q);
        break;
      }
    }
  for (size_t h = 0; h < queue.size(); ++h)
    for (int e = 0; e < 6; ++e) {
      const CellIndex w = step(queue[h], e);
      if (w >= 0 && swept_[size_t(w)] == 1) {
        swept_[size_t(w)] = 2;
        queue.push_back(w);
      }
    }
  int64_t stranded = 0;
  for (CellIndex q : sweep) {
    stranded += swept_[size_t(q)] == 1;
    swept_[size_t(q)] = 0;
  }
  clock_->add(steps + 6 * int64_t(sweep.size()));
  return stranded;
}

bool Extractor::piece_connected(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece) {
  return reach(piece.front(), [&](CellIndex q) { return bool(in_piece[size_t(q)]); }) == int64_t(piece.size());
}

}  // namespace interlock::detail
