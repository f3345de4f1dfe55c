// extract_parts.cpp — Song, Fu, Cohen-Or 2012 piece extraction as ALGORITHM.md §2 gives it.
#include "interlock/extract_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "interlock/random.h"
#include "interlock/timer.h"
#include "detail/voxel_components.h"
#include "interlock/verify_interlocking.h"

namespace interlock {
namespace {

constexpr int kPairsSearched = 50;  // N_b1: nearest blocker/blockee pairs (P12)
constexpr int kPairsKept = 10;      // N_b2: kept by lowest blockee accessibility (P12)
constexpr int kSeedCandidates = 10; // candidate seeds per piece (P12)
constexpr int kKeyTries = 40;

struct Piece {
  std::vector<CellIndex> cells;
  int dir = -1;
};

class Extractor {
 public:
  Extractor(const std::array<int, 3>& dims, const std::vector<uint8_t>& domain, const ExtractOptions& o)
      : dims_(dims), domain_(domain), o_(o), rng_(o.seed ^ 0x6578747261637400ull) {
    cells_ = int64_t(dims[0]) * dims[1] * dims[2];
    stamp_.assign(size_t(cells_), 0);
  }

  /// One full attempt: all n pieces, or false.
  bool attempt(std::vector<Piece>& pieces) {
    label_.assign(size_t(cells_), -1);
    int64_t remaining = 0;
    for (int64_t c = 0; c < cells_; ++c)
      if (domain_[size_t(c)]) {
        label_[size_t(c)] = 0;
        ++remaining;
      }
    pieces.clear();
    const int n = o_.parts;
    // Backtracking (ALGORITHM.md §2.6): when piece j cannot be made, piece j-1 is made
    // again (its growth is random), at most kBacktracks times per piece.
    constexpr int kBacktracks = 4;
    std::vector<int> redo(size_t(n) + 1, 0);
    for (int j = 1; j < n;) {
      if (timed_out()) return false;
      accessibility();
      const int64_t target = remaining / (n - j + 1);
      Piece p;
      const bool ok = j == 1 ? extract_key(target, p) : extract_next(pieces, target, p);
      if (ok) {
        for (CellIndex c : p.cells) label_[size_t(c)] = int16_t(j);
        remaining -= int64_t(p.cells.size());
        pieces.push_back(std::move(p));
        ++j;
        continue;
      }
      if (j == 1 || redo[size_t(j - 1)] >= kBacktracks) return false;
      ++redo[size_t(j - 1)];
      for (int k = j; k <= n; ++k) redo[size_t(k)] = 0;
      for (CellIndex c : pieces.back().cells) label_[size_t(c)] = 0;
      remaining += int64_t(pieces.back().cells.size());
      pieces.pop_back();
      --j;
    }
    Piece last;
    for (int64_t c = 0; c < cells_; ++c)
      if (label_[size_t(c)] == 0) last.cells.push_back(CellIndex(c));
    if (last.cells.empty() || !box_fits(last.cells)) return false;
    for (CellIndex c : last.cells) label_[size_t(c)] = int16_t(n);
    pieces.push_back(std::move(last));
    return true;
  }

  bool timed_out() const { return watch_.seconds() > o_.time_limit_s; }
  Rng& rng() { return rng_; }

 private:
  CellIndex step(CellIndex c, int d) const {
    int q[3] = {c % dims_[0], (c / dims_[0]) % dims_[1], c / (dims_[0] * dims_[1])};
    q[d >> 1] += (d & 1) ? -1 : 1;
    if (q[d >> 1] < 0 || q[d >> 1] >= dims_[size_t(d >> 1)]) return -1;
    return (q[2] * dims_[1] + q[1]) * dims_[0] + q[0];
  }
  bool in_r(CellIndex c) const { return c >= 0 && label_[size_t(c)] == 0; }
  uint32_t next_stamp() {
    if (++stamp_value_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      stamp_value_ = 1;
    }
    return stamp_value_;
  }

  /// Remainder cells on the ray c + t d, t >= 1.
  void ray(CellIndex c, int d, std::vector<CellIndex>& out) const {
    for (CellIndex q = step(c, d); q >= 0; q = step(q, d))
      if (in_r(q)) out.push_back(q);
  }
  /// Remainder cells whose +d ray meets c (c - t d, t >= 0).
  void below(CellIndex c, int d, std::vector<uint8_t>& mark) const {
    for (CellIndex q = c; q >= 0; q = step(q, d ^ 1))
      if (in_r(q)) mark[size_t(q)] = 1;
  }
  /// The last remainder cell of the contiguous run from c along e.
  CellIndex anchor(CellIndex c, int e) const {
    CellIndex last = c;
    for (CellIndex q = step(c, e); in_r(q); q = step(q, e)) last = q;
    return last;
  }

  void accessibility() {
    std::vector<uint8_t> remainder(size_t(cells_), 0);
    for (int64_t c = 0; c < cells_; ++c) remainder[size_t(c)] = label_[size_t(c)] == 0;
    acc_ = detail::accessibility(dims_, remainder);
  }

  /// Adds the remainder cells on the +d ray of every member (removability along d).
  void close_under_rays(std::vector<CellIndex>& set, std::vector<uint8_t>& in_set, int d) const {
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

  bool box_fits(const std::vector<CellIndex>& set) const {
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

  /// Cells reached from `start` through face neighbours that satisfy `inside`.
  template <class Inside>
  int64_t reach(CellIndex start, Inside&& inside) {
    const uint32_t s = next_stamp();
    std::vector<CellIndex> queue{start};
    stamp_[size_t(start)] = s;
    for (size_t h = 0; h < queue.size(); ++h)
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = step(queue[h], d);
        if (q >= 0 && inside(q) && stamp_[size_t(q)] != s) {
          stamp_[size_t(q)] = s;
          queue.push_back(q);
        }
      }
    return int64_t(queue.size());
  }

  /// Whether the remainder minus `in_set` is non-empty and face-connected.
  bool remainder_connected(const std::vector<uint8_t>& in_set) {
    CellIndex start = -1;
    int64_t total = 0;
    for (int64_t c = 0; c < cells_; ++c)
      if (in_r(CellIndex(c)) && !in_set[size_t(c)]) {
        ++total;
        if (start < 0) start = CellIndex(c);
      }
    return start >= 0 && reach(start, [&](CellIndex q) { return in_r(q) && !in_set[size_t(q)]; }) == total;
  }

  /// Shortest path (BFS) through remainder cells not `blocked`, from any `sources` cell to
  /// `goal`; the cells of the path not in `sources`, or empty when there is none.
  std::vector<CellIndex> path_to(const std::vector<CellIndex>& sources, CellIndex goal,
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

  /// Makes the piece blocked along q: the best blocker/blockee pair (b joins the piece, its
  /// neighbour c = b + q stays in the remainder) by a shortest path, closed under rays
  /// along the exit d; adds q's anchor to the forbidden set. False when no pair works.
  bool block_along(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, std::vector<uint8_t>& forbid,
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

  /// Accessibility-weighted random growth towards `target` cells (P12 step K5).
  void expand(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, const std::vector<uint8_t>& forbid,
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
      if (weights.empty()) return;
      double total = std::accumulate(weights.begin(), weights.end(), 0.0), pick = rng_.uniform() * total;
      size_t k = 0;
      while (k + 1 < weights.size() && pick >= weights[k]) pick -= weights[k++];
      for (CellIndex c : sets[k]) {
        in_piece[size_t(c)] = 1;
        piece.push_back(c);
      }
    }
  }

  /// Exact local test C_j^K on the group {previous K-2 pieces, the candidate, the rest}:
  /// in every direction the rest is reachable from the candidate in the group's blocking
  /// graph (ALGORITHM.md §1.6), and the candidate leaves along d.
  bool local_test(const std::vector<Piece>& pieces, const std::vector<uint8_t>& in_piece) const {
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

  /// Whether the piece is one face-connected set.
  bool piece_connected(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece) {
    return reach(piece.front(), [&](CellIndex q) { return bool(in_piece[size_t(q)]); }) == int64_t(piece.size());
  }

  // --- the key (P12 K1..K6) ----------------------------------------------------------------
  bool extract_key(int64_t target, Piece& out) {
    const int64_t max_size = int64_t(std::ceil(double(target) * (1 + o_.size_tolerance)));
    for (int tries = 0; tries < kKeyTries; ++tries) {
      const int d1 = int(rng_.below(6));
      // K1: seeds at the top along d1 with exactly one more exposed face, perpendicular.
      std::vector<std::pair<CellIndex, int>> seeds;
      for (int64_t c = 0; c < cells_; ++c) {
        if (!in_r(CellIndex(c))) continue;
        std::vector<CellIndex> r;
        ray(CellIndex(c), d1, r);
        if (!r.empty()) continue;
        int exposed = 0, side = -1;
        for (int e = 0; e < 6; ++e)
          if (!in_r(step(CellIndex(c), e))) {
            ++exposed;
            if (e != d1) side = e;
          }
        if (exposed == 2 && side >= 0 && (side >> 1) != (d1 >> 1)) seeds.push_back({CellIndex(c), side});
      }
      if (seeds.empty()) continue;
      const auto [s, n] = seeds[rng_.below(seeds.size())];
      // K2: anchors of the already-blocked directions.
      std::vector<uint8_t> forbid(size_t(cells_), 0);
      for (int e = 0; e < 6; ++e)
        if (e != d1 && e != n) below(anchor(s, e), d1, forbid);
      if (forbid[size_t(s)]) continue;
      std::vector<CellIndex> piece{s};
      std::vector<uint8_t> in_piece(size_t(cells_), 0);
      in_piece[size_t(s)] = 1;
      close_under_rays(piece, in_piece, d1);
      // K3/K4: block n with a blocker/blockee pair; its anchor joins the forbidden set.
      if (!block_along(piece, in_piece, forbid, n, d1, max_size)) continue;
      // K5: grow.
      expand(piece, in_piece, forbid, d1, target, max_size);
      // K6: confirm.
      if (!piece_connected(piece, in_piece) || !remainder_connected(in_piece) || !box_fits(piece)) continue;
      bool blocked_all = true;
      for (int e = 0; e < 6 && blocked_all; ++e) {
        if (e == d1) continue;
        bool hit = false;
        for (CellIndex c : piece) {
          const CellIndex q = step(c, e);
          if (in_r(q) && !in_piece[size_t(q)]) {
            hit = true;
            break;
          }
        }
        blocked_all = hit;
      }
      if (!blocked_all) continue;
      out.cells = std::move(piece);
      out.dir = d1;
      return true;
    }
    return false;
  }

  // --- the next pieces (P12 S1..S5) --------------------------------------------------------
  bool extract_next(const std::vector<Piece>& pieces, int64_t target, Piece& out) {
    const Piece& prev = pieces.back();
    const int prev_label = int(pieces.size());
    const int64_t max_size = int64_t(std::ceil(double(target) * (1 + o_.size_tolerance)));
    // S1: seeds with the previous piece right ahead along a direction perpendicular to its own.
    struct Seed {
      CellIndex s;
      int d;
      double key;
    };
    std::vector<Seed> seeds;
    for (CellIndex c : prev.cells)
      for (int e = 0; e < 6; ++e) {
        if ((e >> 1) == (prev.dir >> 1) && o_.group_size <= 3) continue;
        const CellIndex s = step(c, e ^ 1);  // s + e = c
        if (!in_r(s)) continue;
        seeds.push_back({s, e, 0});
      }
    if (seeds.empty()) return false;
    // Rank by accessibility and by how far the ray reaches (average of the two ranks).
    std::vector<double> acc_rank(seeds.size()), len_rank(seeds.size());
    std::vector<size_t> order(seeds.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> reach(seeds.size());
    for (size_t i = 0; i < seeds.size(); ++i) {
      std::vector<CellIndex> r;
      ray(seeds[i].s, seeds[i].d, r);
      reach[i] = double(r.size());
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return acc_[size_t(seeds[a].s)] < acc_[size_t(seeds[b].s)]; });
    for (size_t i = 0; i < order.size(); ++i) acc_rank[order[i]] = double(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return reach[a] < reach[b]; });
    for (size_t i = 0; i < order.size(); ++i) len_rank[order[i]] = double(i);
    for (size_t i = 0; i < seeds.size(); ++i) seeds[i].key = acc_rank[i] + len_rank[i] + rng_.uniform();
    std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.key < b.key; });
    if (int(seeds.size()) > kSeedCandidates) seeds.resize(size_t(kSeedCandidates));

    for (const Seed& seed : seeds) {
      const int d = seed.d;
      std::vector<CellIndex> piece{seed.s};
      std::vector<uint8_t> in_piece(size_t(cells_), 0), forbid(size_t(cells_), 0);
      in_piece[size_t(seed.s)] = 1;
      // S2: the remainder cells beyond the previous piece on the seed's ray must come along.
      std::vector<CellIndex> beyond;
      ray(seed.s, d, beyond);
      bool ok = true;
      for (CellIndex t : beyond) {
        if (in_piece[size_t(t)]) continue;
        std::vector<CellIndex> p = path_to(piece, t, forbid);
        if (p.empty()) {
          ok = false;
          break;
        }
        for (CellIndex c : p)
          if (!in_piece[size_t(c)]) {
            in_piece[size_t(c)] = 1;
            piece.push_back(c);
          }
      }
      if (!ok) continue;
      close_under_rays(piece, in_piece, d);
      if (int64_t(piece.size()) > max_size) continue;
      // S3: blocked in every other direction; along the previous piece's direction by the
      // remainder alone (it must not move out together with it).
      for (int q = 0; q < 6 && ok; ++q) {
        if (q == d) continue;
        CellIndex contact = -1;
        bool by_prev = false;
        for (CellIndex c : piece) {
          const CellIndex v = step(c, q);
          if (in_r(v) && !in_piece[size_t(v)]) {
            contact = v;
            break;
          }
          if (v >= 0 && label_[size_t(v)] == prev_label && q != prev.dir) by_prev = true;
        }
        if (contact >= 0) {
          below(anchor(contact, q), d, forbid);
          if (forbid[size_t(seed.s)]) ok = false;
        } else if (!by_prev) {
          ok = block_along(piece, in_piece, forbid, q, d, max_size);
        }
      }
      if (!ok) continue;
      for (CellIndex c : piece)
        if (forbid[size_t(c)]) ok = false;
      if (!ok) continue;
      // S4: grow, then confirm.
      expand(piece, in_piece, forbid, d, target, max_size);
      if (!piece_connected(piece, in_piece) || !remainder_connected(in_piece) || !box_fits(piece)) continue;
      // S5: the exact local test.
      if (!local_test(pieces, in_piece)) continue;
      out.cells = std::move(piece);
      out.dir = d;
      return true;
    }
    return false;
  }

  std::array<int, 3> dims_;
  const std::vector<uint8_t>& domain_;
  ExtractOptions o_;
  Rng rng_;
  int64_t cells_ = 0;
  std::vector<int16_t> label_;
  std::vector<float> acc_;
  std::vector<uint32_t> stamp_;
  uint32_t stamp_value_ = 0;
  std::vector<CellIndex> parent_;
  Stopwatch watch_;
};

}  // namespace

Result<ExtractResult> extract_parts(const std::array<int, 3>& dims, const std::vector<uint8_t>& internal_cells,
                                    const ExtractOptions& options) {
  Stopwatch watch;
  const int64_t cells = int64_t(dims[0]) * dims[1] * dims[2];
  // The pieces grow in one face-connected volume; smaller islands of internal voxels are
  // left out here and attached later like boundary voxels.
  const std::vector<uint8_t> internal = detail::largest_component(dims, internal_cells);
  const int64_t domain = std::count(internal.begin(), internal.end(), uint8_t(1));
  if (options.parts < 2) return make_error(ErrorCode::InvalidArgument, "--parts must be at least 2");
  if (options.group_size < 3) return make_error(ErrorCode::InvalidArgument, "--group-size must be at least 3");
  if (domain < 2 * options.parts)
    return make_error(ErrorCode::NoSolution, std::to_string(domain) + " internal voxels are too few for " +
                                                 std::to_string(options.parts) +
                                                 " parts; use fewer parts or a finer grid (--resolution)");
  Extractor ex(dims, internal, options);
  VerifyOptions verify;
  verify.group_size = options.group_size;
  verify.build_volume = options.build_volume;
  for (int restart = 0; restart <= options.max_restarts && !ex.timed_out(); ++restart) {
    std::vector<Piece> pieces;
    if (!ex.attempt(pieces)) continue;
    ExtractResult out;
    PartLayout& layout = out.layout;
    layout.dims = dims;
    layout.part_count = options.parts;
    layout.labels.assign(size_t(cells), 0);
    layout.solid = internal;
    layout.directions.assign(size_t(options.parts), -1);
    for (size_t k = 0; k < pieces.size(); ++k) {
      for (CellIndex c : pieces[k].cells) layout.labels[size_t(c)] = PartId(k + 1);
      layout.directions[k] = int8_t(pieces[k].dir);
    }
    // Every result passes the independent verifier before it leaves this stage.
    if (!verify_interlocking(layout, verify).ok) continue;
    out.restarts = restart;
    out.excluded_cells = std::count(internal_cells.begin(), internal_cells.end(), uint8_t(1)) - domain;
    out.seconds = watch.seconds();
    return out;
  }
  return make_error(ErrorCode::NoSolution,
                    "no interlocking layout of " + std::to_string(options.parts) + " parts found in " +
                        std::to_string(int(watch.seconds() + 0.5)) + " s; try fewer parts (--parts), a finer grid " +
                        "(--resolution), a larger --group-size, or another --seed");
}

}  // namespace interlock
