// extractor_grow.cpp — the extraction's growing steps: rays, paths, blocker/blockee pairs,
// accessibility-weighted growth and the exact local test C_j^K (the connectivity tests
// are in extractor_connect.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "detail/voxel_components.h"
#include "stages/extractor.h"

namespace interlock::detail {

void Extractor::close_under_rays(std::vector<CellIndex>& set, std::vector<uint8_t>& in_set, int d) const {
  const size_t n = set.size();
  std::vector<CellIndex>& r = rays_scratch_;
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
  if (!has_limit_) return true;
  MaterialBox b;
  for (CellIndex c : set) b.add(box_[size_t(c)]);
  return fits(b);
}

std::vector<CellIndex> Extractor::path_to(const std::vector<CellIndex>& sources, CellIndex goal,
                                 const std::vector<uint8_t>& blocked) {
  const uint32_t s = next_stamp();
  parent_.resize(size_t(cells_));
  std::vector<CellIndex>& queue = path_queue_;  // kept: no allocation per call
  queue.clear();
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
      clock_->add(int64_t(queue.size()));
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
  clock_->add(int64_t(queue.size()));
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
  std::vector<uint8_t> blocked(forbid.size()), in_add;
  std::vector<CellIndex> grown;
  MaterialBox piece_box;  // the box of piece + grown, for box_fits() without a copy
  for (CellIndex c : piece) piece_box.add(box_[size_t(c)]);
  for (const Pair& p : pairs) {
    blocked = forbid;
    below(p.c, d, blocked);  // a piece cell below the blocker would push it out on the way
    if (blocked[size_t(p.b)]) continue;
    std::vector<CellIndex> add = in_piece[size_t(p.b)] ? std::vector<CellIndex>{} : path_to(piece, p.b, blocked);
    if (!in_piece[size_t(p.b)] && add.empty()) continue;
    in_add = in_piece;
    grown.clear();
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
    if (has_limit_) {
      MaterialBox b = piece_box;
      for (CellIndex c : grown) b.add(box_[size_t(c)]);
      if (!fits(b)) continue;
    }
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
              int d, int64_t target, int64_t max_size, const std::function<void()>& on_growth) {
  // The frontier is kept incrementally: a cell u next to the piece, the set S(u) = u and the
  // remainder cells on its +d ray that would come with it, and its weight. Adding cells
  // only changes S for cells below them along d, so only those are recomputed. Sizes and
  // boxes only grow, so a set that breaks a limit stays out for the rest of the growth.
  struct Entry {
    CellIndex u;
    std::vector<CellIndex> fresh;
    double w = 0;
    bool dirty = true;
    bool cuts = false;  // its set cut the remainder when last drawn
  };
  std::vector<Entry> front;
  std::vector<int32_t> dirty, retry;  // retry: rejected for reasons the growth can undo
  slot_.resize(size_t(cells_), -1);
  // Weights in a Fenwick tree over frontier slots: sampling and updates in O(log F).
  tree_.assign(size_t(cells_) + 1, 0.0);
  auto tree_add = [&](size_t i, double v) {
    for (++i; i < tree_.size(); i += i & (~i + 1)) tree_[i] += v;
  };
  auto tree_find = [&](double pick) {  // smallest slot whose prefix sum exceeds pick
    size_t pos = 0, mask = 1;
    while (mask * 2 < tree_.size()) mask *= 2;
    for (; mask; mask /= 2)
      if (pos + mask < tree_.size() && tree_[pos + mask] <= pick) {
        pos += mask;
        pick -= tree_[pos];
      }
    return std::min(pos, front.size() - 1);
  };
  auto set_w = [&](Entry& en, double v) {
    tree_add(size_t(slot_[size_t(en.u)]), v - en.w);
    en.w = v;
  };
  auto add_front = [&](CellIndex u) {
    if (!in_r(u) || in_piece[size_t(u)] || forbid[size_t(u)] || slot_[size_t(u)] >= 0) return;
    slot_[size_t(u)] = int32_t(front.size());
    dirty.push_back(int32_t(front.size()));
    front.push_back({u, {}, 0, true});
  };
  auto dirty_below = [&](CellIndex x) {
    for (CellIndex q = step(x, d ^ 1); q >= 0; q = step(q, d ^ 1)) {
      const int32_t sl = slot_[size_t(q)];
      if (sl >= 0 && !front[size_t(sl)].dirty) {
        front[size_t(sl)].dirty = true;
        dirty.push_back(sl);
      }
    }
  };
  for (CellIndex c : piece)
    for (int e = 0; e < 6; ++e) add_front(step(c, e));
  MaterialBox piece_box;
  for (CellIndex c : piece) piece_box.add(box_[size_t(c)]);
  auto fits_with = [&](const std::vector<CellIndex>& add) {
    if (!has_limit_) return true;
    MaterialBox b = piece_box;
    for (CellIndex c : add) b.add(box_[size_t(c)]);
    return fits(b);
  };
  auto refresh = [&](Entry& en) {
    clock_->add(1);
    en.dirty = false;
    en.fresh.clear();
    set_w(en, 0);
    if (in_piece[size_t(en.u)]) return;
    std::vector<CellIndex>& s = ray_scratch_;  // kept: no allocation per refresh
    s.assign(1, en.u);
    ray(en.u, d, s);
    double sum = 0;
    for (CellIndex c : s) {
      if (in_piece[size_t(c)]) continue;
      if (forbid[size_t(c)]) return;
      en.fresh.push_back(c);
      sum += acc_[size_t(c)];
    }
    // The set joins the piece as one: a ray cell after a gap needs a piece neighbour.
    for (size_t i = 1; i < en.fresh.size(); ++i) {
      if (step(en.fresh[i - 1], d) == en.fresh[i]) continue;
      bool touches = false;
      for (int e = 0; e < 6 && !touches; ++e) {
        const CellIndex q = step(en.fresh[i], e);
        touches = q >= 0 && in_piece[size_t(q)];
      }
      if (!touches) {
        retry.push_back(slot_[size_t(en.u)]);
        return;
      }
    }
    // With a build volume, cells on the remainder's box faces are preferred, so the box
    // shrinks (ALGORITHM.md §2.5): the last part is what remains and must fit too.
    const double face = has_limit_ && on_box_face(en.u) ? 1 + knobs.box_face_bonus : 1;
    set_w(en, face * std::pow(sum + 1e-6, -o_.beta));
  };
  // Adds cells to the piece (in_piece is set by the caller or here) and updates the frontier.
  auto add_cells = [&](std::vector<CellIndex> add) {
    clock_->add(int64_t(add.size()));
    for (CellIndex c : add) {
      in_piece[size_t(c)] = 1;
      piece.push_back(c);
      piece_box.add(box_[size_t(c)]);
      const int32_t sl = slot_[size_t(c)];
      if (sl >= 0) {
        set_w(front[size_t(sl)], 0);
        front[size_t(sl)].dirty = false;
      }
    }
    for (CellIndex c : add) {
      dirty_below(c);
      for (int e = 0; e < 6; ++e) add_front(step(c, e));
    }
    for (int32_t sl : retry)
      if (!front[size_t(sl)].dirty) {
        front[size_t(sl)].dirty = true;
        front[size_t(sl)].cuts = false;
        dirty.push_back(sl);
      }
    retry.clear();
  };
  for (int64_t steps = 0; int64_t(piece.size()) < target; ++steps) {
    // Out of budget: the attempt ends at its next node anyway (attempt() checks there), so
    // the growth stops now. One level's candidates are 40 seeds' growths, and on a large
    // grid (a 3 mm plate at resolution 204, parts of 20,000 cells) one level took 185 s of
    // a round given 1 s; the budget is still counted work, so this repeats on any machine.
    if (steps % 32 == 31 && timed_out()) break;
    for (int32_t sl : dirty)
      if (front[size_t(sl)].dirty) refresh(front[size_t(sl)]);
    dirty.clear();
    // Sample by weight; a set that breaks a limit or would cut the remainder in two is
    // dropped and the draw repeated (the remainder must stay one piece).
    bool added = false;
    for (int misses = 0; !added && misses < 4;) {
      double total = 0;
      for (size_t i = front.size(); i > 0; i -= i & (~i + 1)) total += tree_[i];
      if (!(total > 1e-300)) break;
      Entry& en = front[tree_find(rng_.uniform() * total)];
      if (en.w == 0) {  // rounding at the end of the tree
        ++misses;
        continue;
      }
      if (int64_t(piece.size() + en.fresh.size()) > max_size || !fits_with(en.fresh)) {
        set_w(en, 0);  // sizes and boxes only grow: out for good
        continue;
      }
      if (!removal_keeps_remainder_connected(en.fresh, in_piece)) {
        set_w(en, 0);
        en.cuts = true;
        retry.push_back(slot_[size_t(en.u)]);
        continue;
      }
      add_cells(en.fresh);
      added = true;
      if (on_growth) on_growth();
    }
    // Stuck: every set left cuts the remainder. Take one with what it cuts off. Only with
    // a build volume, where pieces must be compact and a stuck piece is a lost candidate
    // (the Table 1 volumes); without one it costs more than it finds (each try searches
    // the whole remainder: the 25^3 cube's 10 parts took 14.8 s instead of 5.9 s).
    if (!added && has_limit_) {
      std::vector<int32_t> cutting;
      for (int32_t sl : retry)
        if (front[size_t(sl)].cuts && !front[size_t(sl)].fresh.empty()) cutting.push_back(sl);
      std::sort(cutting.begin(), cutting.end());
      cutting.erase(std::unique(cutting.begin(), cutting.end()), cutting.end());
      for (size_t t = 0; t < cutting.size() && t < 4 && !added; ++t) {
        std::vector<CellIndex> trial(piece);
        std::vector<uint8_t> in_trial(in_piece);
        for (CellIndex c : front[size_t(cutting[t])].fresh)
          if (!in_trial[size_t(c)]) {
            in_trial[size_t(c)] = 1;
            trial.push_back(c);
          }
        clock_->add(cells_ / 8);
        if (!absorb_cut_off(trial, in_trial, d, max_size)) continue;
        const std::vector<CellIndex> add(trial.begin() + std::ptrdiff_t(piece.size()), trial.end());
        bool ok = fits_with(add);
        for (CellIndex c : add) ok = ok && !forbid[size_t(c)];
        if (!ok) continue;
        add_cells(add);
        added = true;
        if (on_growth) on_growth();
      }
    }
    if (!added) break;
  }
  for (const Entry& en : front) slot_[size_t(en.u)] = -1;
}

bool Extractor::local_test(const std::vector<Piece>& pieces, const std::vector<CellIndex>& piece,
                           const std::vector<uint8_t>& in_piece) const {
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
  // adj[dir][a][b]: moving a along dir hits b. Every edge has an end in a group piece or
  // the candidate (the rest is one node), so only their cells are visited. Up to 32 nodes
  // (group sizes up to 32) as bit rows, searched by bit operations; else as bytes.
  const bool bits = nodes <= 32;
  std::array<uint32_t, 6 * 32> rows{};
  std::vector<uint8_t> adj(bits ? 0 : size_t(6 * nodes * nodes), 0);
  auto visit = [&](CellIndex c) {
    const int a = node_of(c);
    for (int dir = 0; dir < 6; ++dir) {
      const int b = node_of(step(c, dir));
      if (b < 0 || b == a) continue;
      if (bits) {
        rows[size_t(dir * 32 + a)] |= 1u << b;
        rows[size_t((dir ^ 1) * 32 + b)] |= 1u << a;
      } else {
        adj[size_t((dir * nodes + a) * nodes + b)] = 1;
        adj[size_t(((dir ^ 1) * nodes + b) * nodes + a)] = 1;
      }
    }
  };
  for (CellIndex c : piece) visit(c);
  int64_t visited = int64_t(piece.size());
  for (int l = first; l < j; ++l) {
    for (CellIndex c : pieces[size_t(l - 1)].cells) visit(c);
    visited += int64_t(pieces[size_t(l - 1)].cells.size());
  }
  clock_->add(visited);
  // Every direction, the exit d included: along d the previous piece still blocks.
  if (bits) {
    for (int dir = 0; dir < 6; ++dir) {
      uint32_t seen = 1u << (nodes - 2), frontier = seen;
      while (frontier) {
        const int a = __builtin_ctz(frontier);
        frontier &= frontier - 1;
        const uint32_t add = rows[size_t(dir * 32 + a)] & ~seen;
        seen |= add;
        frontier |= add;
      }
      if (!(seen >> (nodes - 1) & 1u)) return false;
    }
    return true;
  }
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

void Extractor::accessibility() {
  std::vector<uint8_t> remainder(size_t(cells_), 0);
  for (int64_t c = 0; c < cells_; ++c) remainder[size_t(c)] = label_[size_t(c)] == 0;
  acc_ = detail::accessibility(dims_, remainder);
  // The remainder's box, for steering it into the build volume.
  for (int a = 0; a < 3; ++a) {
    r_lo_[size_t(a)] = dims_[size_t(a)];
    r_hi_[size_t(a)] = -1;
  }
  for (int64_t c = 0; c < cells_; ++c)
    if (remainder[size_t(c)])
      for (int a = 0; a < 3; ++a) {
        const int q = coord(CellIndex(c), a);
        r_lo_[size_t(a)] = std::min(r_lo_[size_t(a)], q);
        r_hi_[size_t(a)] = std::max(r_hi_[size_t(a)], q);
      }
  if (!has_limit_) return;
  // The remainder's cells by each face of their boxes, for candidate_box_excess().
  std::vector<CellIndex> all;
  for (int64_t c = 0; c < cells_; ++c)
    if (remainder[size_t(c)] && !box_[size_t(c)].empty()) all.push_back(CellIndex(c));
  for (int f = 5; f >= 0; --f) {
    const int a = f >> 1;
    extreme_[size_t(f)] = all;
    std::vector<CellIndex>& order = extreme_[size_t(f)];
    if (f & 1)
      std::sort(order.begin(), order.end(),
                [&](CellIndex p, CellIndex q) { return box_[size_t(p)].hi[a] > box_[size_t(q)].hi[a]; });
    else
      std::sort(order.begin(), order.end(),
                [&](CellIndex p, CellIndex q) { return box_[size_t(p)].lo[a] < box_[size_t(q)].lo[a]; });
  }
}

}  // namespace interlock::detail
