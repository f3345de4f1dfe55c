// extractor_grow.cpp — the extraction's growing steps: rays, paths, blocker/blockee pairs,
// accessibility-weighted growth, connectivity and the exact local test C_j^K.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "detail/voxel_components.h"
#include "stages/extractor.h"

namespace interlock::detail {

void Extractor::close_under_rays(std::vector<CellIndex>& set, std::vector<uint8_t>& in_set, int d) const {
  const size_t n = set.size();
  std::vector<CellIndex> r;
  for (size_t i = 0; i < n; ++i) {
    r.clear();
    ray(set[i], d, r);
    for (CellIndex q : r)
      if (!in_set[size_t(q)]) {
        in_set[size_t(q)] = 1;
        set.push_back(q);
      }
  }
}

bool Extractor::box_fits(const std::vector<CellIndex>& set) const {
  if (o_.build_volume[0] <= 0) return true;
  int lo[3] = {dims_[0], dims_[1], dims_[2]}, hi[3] = {-1, -1, -1};
  for (CellIndex c : set) {
    const int q[3] = {c % dims_[0], (c / dims_[0]) % dims_[1], c / (dims_[0] * dims_[1])};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], q[a]);
      hi[a] = std::max(hi[a], q[a]);
    }
  }
  std::array<int, 3> e = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1}, w = o_.build_volume;
  std::sort(e.begin(), e.end());
  std::sort(w.begin(), w.end());
  return e[0] <= w[0] && e[1] <= w[1] && e[2] <= w[2];
}

int Extractor::locally_connected_without(CellIndex c, const std::vector<uint8_t>& removed) {
  // The cell's remaining face neighbours must be joined to each other through remainder
  // cells that are not removed. Checked inside the 3x3x3 block around the cell only.
  CellIndex targets[6];
  int count = 0;
  for (int d = 0; d < 6; ++d) {
    const CellIndex q = step(c, d);
    if (in_r(q) && !removed[size_t(q)]) targets[count++] = q;
  }
  if (count <= 1) return 1;
  // Constant-time first: are the neighbours joined inside the 3x3x3 block?
  {
    const int x0 = c % dims_[0], y0 = (c / dims_[0]) % dims_[1], z0 = c / (dims_[0] * dims_[1]);
    auto alive = [&](int dx, int dy, int dz) {
      const int x = x0 + dx, y = y0 + dy, z = z0 + dz;
      if ((!dx && !dy && !dz) || x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return false;
      const CellIndex q = (z * dims_[1] + y) * dims_[0] + x;
      return in_r(q) && !removed[size_t(q)];
    };
    bool seen[27] = {};
    int queue[27], head = 0, tail = 0;
    const CellIndex t0 = targets[0];
    const int sx = t0 % dims_[0] - x0, sy = (t0 / dims_[0]) % dims_[1] - y0, sz = t0 / (dims_[0] * dims_[1]) - z0;
    queue[tail++] = (sz + 1) * 9 + (sy + 1) * 3 + (sx + 1);
    seen[queue[0]] = true;
    while (head < tail) {
      const int p = queue[head++];
      const int px = p % 3 - 1, py = (p / 3) % 3 - 1, pz = p / 9 - 1;
      const int nb[6][3] = {{px + 1, py, pz}, {px - 1, py, pz}, {px, py + 1, pz}, {px, py - 1, pz}, {px, py, pz + 1}, {px, py, pz - 1}};
      for (const auto& q : nb) {
        if (q[0] < -1 || q[1] < -1 || q[2] < -1 || q[0] > 1 || q[1] > 1 || q[2] > 1) continue;
        const int qi = (q[2] + 1) * 9 + (q[1] + 1) * 3 + (q[0] + 1);
        if (seen[qi] || !alive(q[0], q[1], q[2])) continue;
        seen[qi] = true;
        queue[tail++] = qi;
      }
    }
    bool all = true;
    for (int t = 1; t < count && all; ++t) {
      const CellIndex tq = targets[t];
      const int tx = tq % dims_[0] - x0, ty = (tq / dims_[0]) % dims_[1] - y0, tz = tq / (dims_[0] * dims_[1]) - z0;
      all = seen[(tz + 1) * 9 + (ty + 1) * 3 + (tx + 1)];
    }
    if (all) return 1;
  }
  return -1;  // joined, if at all, outside the block: the caller asks a full BFS
}

bool Extractor::removal_keeps_remainder_connected(const std::vector<CellIndex>& cells, std::vector<uint8_t>& in_set) {
  // Remove the cells one by one; while each one's neighbours stay locally joined, the
  // remainder stays connected (the remainder is connected before). Otherwise ask a BFS.
  int local = 1;  // 1 connected, 0 cut, -1 unknown
  for (CellIndex c : cells) {
    in_set[size_t(c)] = 1;
    if (local == 1) local = locally_connected_without(c, in_set);
  }
  if (local == 1 || (local < 0 && remainder_connected(in_set))) return true;
  for (CellIndex c : cells) in_set[size_t(c)] = 0;
  return false;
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

std::vector<CellIndex> Extractor::path_to(const std::vector<CellIndex>& sources, CellIndex goal,
                                 const std::vector<uint8_t>& blocked) {
  const uint32_t s = next_stamp();
  parent_.resize(size_t(cells_));
  std::vector<CellIndex> queue;
  for (CellIndex c : sources) {
    stamp_[size_t(c)] = s;
    parent_[size_t(c)] = -1;
    queue.push_back(c);
  }
  for (size_t h = 0; h < queue.size(); ++h) {
    const CellIndex c = queue[h];
    if (c == goal) {
      std::vector<CellIndex> path;
      for (CellIndex q = c; q >= 0 && parent_[size_t(q)] >= 0; q = parent_[size_t(q)]) path.push_back(q);
      if (std::find(sources.begin(), sources.end(), c) == sources.end() && path.empty()) path.push_back(c);
      return path;
    }
    for (int d = 0; d < 6; ++d) {
      const CellIndex q = step(c, d);
      if (!in_r(q) || blocked[size_t(q)] || stamp_[size_t(q)] == s) continue;
      stamp_[size_t(q)] = s;
      parent_[size_t(q)] = c;
      queue.push_back(q);
    }
  }
  return {};
}

bool Extractor::block_along(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, std::vector<uint8_t>& forbid,
                   int q, int d, int64_t max_size) {
  // The nearest pairs, by BFS from the piece through the remainder.
  struct Pair {
    CellIndex b, c;
  };
  std::vector<Pair> pairs;
  {
    const uint32_t s = next_stamp();
    std::vector<CellIndex> queue(piece);
    for (CellIndex c : piece) stamp_[size_t(c)] = s;
    for (size_t h = 0; h < queue.size() && int(pairs.size()) < kPairsSearched; ++h) {
      const CellIndex b = queue[h];
      const CellIndex c = step(b, q);
      if (in_r(c) && !in_piece[size_t(c)] && !forbid[size_t(c)]) pairs.push_back({b, c});
      for (int e = 0; e < 6; ++e) {
        const CellIndex n = step(b, e);
        if (!in_r(n) || forbid[size_t(n)] || stamp_[size_t(n)] == s) continue;
        stamp_[size_t(n)] = s;
        queue.push_back(n);
      }
    }
  }
  if (pairs.empty()) return false;
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const Pair& a, const Pair& b) { return acc_[size_t(a.b)] < acc_[size_t(b.b)]; });
  if (int(pairs.size()) > kPairsKept) pairs.resize(size_t(kPairsKept));
  std::vector<CellIndex> best;
  CellIndex best_c = -1;
  double best_score = INFINITY;
  std::vector<uint8_t> blocked(forbid.size());
  for (const Pair& p : pairs) {
    blocked = forbid;
    below(p.c, d, blocked);  // a piece cell below the blocker would push it out on the way
    if (blocked[size_t(p.b)]) continue;
    std::vector<CellIndex> add = in_piece[size_t(p.b)] ? std::vector<CellIndex>{} : path_to(piece, p.b, blocked);
    if (!in_piece[size_t(p.b)] && add.empty()) continue;
    std::vector<uint8_t> in_add(in_piece);
    std::vector<CellIndex> grown;
    for (CellIndex c : add)
      if (!in_add[size_t(c)]) {
        in_add[size_t(c)] = 1;
        grown.push_back(c);
      }
    close_under_rays(grown, in_add, d);
    bool bad = int64_t(piece.size() + grown.size()) > max_size;
    double score = 0;
    for (CellIndex c : grown) {
      if (blocked[size_t(c)]) bad = true;
      score += acc_[size_t(c)];
    }
    if (bad) continue;
    // Connectivity of the remainder: unmark the grown cells and remove them one by one.
    for (CellIndex c : grown) in_add[size_t(c)] = 0;
    if (!removal_keeps_remainder_connected(grown, in_add)) continue;
    std::vector<CellIndex> all(piece);
    all.insert(all.end(), grown.begin(), grown.end());
    if (!box_fits(all)) continue;
    if (score < best_score) {
      best_score = score;
      best = grown;
      best_c = p.c;
    }
  }
  if (best_c < 0) return false;
  for (CellIndex c : best) {
    in_piece[size_t(c)] = 1;
    piece.push_back(c);
  }
  below(anchor(best_c, q), d, forbid);
  return true;
}

void Extractor::expand(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, const std::vector<uint8_t>& forbid,
              int d, int64_t target, int64_t max_size) {
  std::vector<CellIndex> candidates, s_cells, best_s;
  std::vector<double> weights;
  std::vector<std::vector<CellIndex>> sets;
  while (int64_t(piece.size()) < target) {
    const uint32_t st = next_stamp();
    candidates.clear();
    for (CellIndex c : piece)
      for (int e = 0; e < 6; ++e) {
        const CellIndex u = step(c, e);
        if (!in_r(u) || in_piece[size_t(u)] || forbid[size_t(u)] || stamp_[size_t(u)] == st) continue;
        stamp_[size_t(u)] = st;
        candidates.push_back(u);
      }
    weights.clear();
    sets.clear();
    for (CellIndex u : candidates) {
      std::vector<CellIndex> s{u};
      ray(u, d, s);
      bool ok = int64_t(piece.size()) + int64_t(s.size()) <= max_size;
      double sum = 0;
      std::vector<CellIndex> fresh;
      for (CellIndex c : s) {
        if (in_piece[size_t(c)]) continue;
        if (forbid[size_t(c)]) ok = false;
        fresh.push_back(c);
        sum += acc_[size_t(c)];
      }
      if (!ok || fresh.empty()) continue;
      if (o_.build_volume[0] > 0) {
        std::vector<CellIndex> all(piece);
        all.insert(all.end(), fresh.begin(), fresh.end());
        if (!box_fits(all)) continue;
      }
      weights.push_back(std::pow(sum + 1e-6, -o_.beta));
      sets.push_back(std::move(fresh));
    }
    // Sample by weight; a choice that would cut the remainder in two is dropped and the
    // draw repeated (the remainder must stay one piece for the next pieces).
    bool added = false;
    while (!added) {
      const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
      if (!(total > 0)) return;
      double pick = rng_.uniform() * total;
      size_t k = 0;
      while (k + 1 < weights.size() && pick >= weights[k]) pick -= weights[k++];
      if (removal_keeps_remainder_connected(sets[k], in_piece)) {
        for (CellIndex c : sets[k]) piece.push_back(c);
        added = true;
      } else {
        for (CellIndex c : sets[k]) in_piece[size_t(c)] = 0;
        weights[k] = 0;
      }
    }
  }
}

bool Extractor::local_test(const std::vector<Piece>& pieces, const std::vector<uint8_t>& in_piece) const {
  const int j = int(pieces.size()) + 1;
  const int first = std::max(1, j - o_.group_size + 2);
  const int nodes = j - first + 2;  // previous group pieces, the candidate, the rest
  auto node_of = [&](CellIndex c) -> int {
    if (c < 0) return -1;
    if (in_piece[size_t(c)]) return nodes - 2;
    const int l = label_[size_t(c)];
    if (l == 0) return nodes - 1;
    if (l >= first && l < j) return l - first;
    return -1;
  };
  // adj[dir][a][b]: moving a along dir hits b.
  std::vector<uint8_t> adj(size_t(6 * nodes * nodes), 0);
  for (int64_t c = 0; c < cells_; ++c) {
    const int a = node_of(CellIndex(c));
    if (a < 0) continue;
    for (int dir = 0; dir < 6; ++dir) {
      const int b = node_of(step(CellIndex(c), dir));
      if (b >= 0 && b != a) adj[size_t((dir * nodes + a) * nodes + b)] = 1;
    }
  }
  // Every direction, the exit d included: along d the previous piece still blocks.
  for (int dir = 0; dir < 6; ++dir) {
    std::vector<uint8_t> seen(size_t(nodes), 0);
    std::vector<int> queue{nodes - 2};
    seen[size_t(nodes - 2)] = 1;
    for (size_t h = 0; h < queue.size(); ++h)
      for (int b = 0; b < nodes; ++b)
        if (!seen[size_t(b)] && adj[size_t((dir * nodes + queue[h]) * nodes + b)]) {
          seen[size_t(b)] = 1;
          queue.push_back(b);
        }
    if (!seen[size_t(nodes - 1)]) return false;
  }
  return true;
}

bool Extractor::piece_connected(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece) {
  return reach(piece.front(), [&](CellIndex q) { return bool(in_piece[size_t(q)]); }) == int64_t(piece.size());
}

void Extractor::accessibility() {
  std::vector<uint8_t> remainder(size_t(cells_), 0);
  for (int64_t c = 0; c < cells_; ++c) remainder[size_t(c)] = label_[size_t(c)] == 0;
  acc_ = detail::accessibility(dims_, remainder);
}

}  // namespace interlock::detail
