// extractor_pieces.cpp — the candidates for each piece: keys (P12 K1..K6) and the next
// pieces (P12 S1..S5, accepted by the exact local test), and how they are ranked.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "stages/extractor.h"

namespace interlock::detail {

double Extractor::score(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece, double excess) {
  clock_->add(int64_t(piece.size()));
  // Surface of R \ P minus surface of R: faces P now exposes in the remainder, minus the
  // faces of P that were on R's surface already.
  double delta = 0;
  for (CellIndex c : piece)
    for (int e = 0; e < 6; ++e) {
      const CellIndex q = step(c, e);
      delta += in_r(q) ? (in_piece[size_t(q)] ? 0 : 1) : -1;
    }
  // Thin remainder cells (at most two remainder neighbours) made by the removal: the later
  // pieces cannot be blocked by a wire.
  double thin = 0;
  if (knobs.thin_weight > 0) {
    const uint32_t st = next_stamp();
    for (CellIndex c : piece)
      for (int e = 0; e < 6; ++e) {
        const CellIndex q = step(c, e);
        if (!in_r(q) || in_piece[size_t(q)] || stamp_[size_t(q)] == st) continue;
        stamp_[size_t(q)] = st;
        int nb = 0;
        for (int f = 0; f < 6; ++f) {
          const CellIndex w = step(q, f);
          nb += in_r(w) && !in_piece[size_t(w)];
        }
        thin += nb <= 2;
      }
  }
  return delta + knobs.thin_weight * thin + knobs.box_weight * excess + knobs.noise * rng_.uniform();
}

void Extractor::key_candidates(int64_t target, std::vector<Candidate>& out) {
  const int64_t max_size = int64_t(std::ceil(double(target) * (1 + o_.size_tolerance)));
  // K1: seeds at the top along d1 with exactly one more exposed face, perpendicular. They
  // depend on d1 only: found once per direction (a scan of the grid, counted).
  std::array<std::vector<std::pair<CellIndex, int>>, 6> seeds_along;
  std::array<bool, 6> scanned{};
  for (int tries = 0; tries < kKeyTries && int(out.size()) < knobs.key_candidates && !timed_out(); ++tries) {
    const int d1 = int(rng_.below(6));
    std::vector<std::pair<CellIndex, int>>& seeds = seeds_along[size_t(d1)];
    if (!scanned[size_t(d1)]) {
      scanned[size_t(d1)] = true;
      clock_->add(cells_);
      for (int64_t c = 0; c < cells_; ++c) {
        if (!in_r(CellIndex(c))) continue;
        bool top = true;  // no remainder cell on the ray along d1
        for (CellIndex q = step(CellIndex(c), d1); q >= 0 && top; q = step(q, d1)) top = !in_r(q);
        if (!top) continue;
        int exposed = 0, side = -1;
        for (int e = 0; e < 6; ++e)
          if (!in_r(step(CellIndex(c), e))) {
            ++exposed;
            if (e != d1) side = e;
          }
        if (exposed == 2 && side >= 0 && (side >> 1) != (d1 >> 1)) seeds.push_back({CellIndex(c), side});
      }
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
    if (double(piece.size()) < knobs.min_fill(target, false) * double(target)) continue;
    if (!piece_connected(piece, in_piece) || !remainder_connected(in_piece) || !box_fits(piece)) continue;
    bool blocked_all = true;
    for (int e = 0; e < 6 && blocked_all; ++e)
      if (e != d1) blocked_all = remainder_contact(piece, in_piece, e) >= 0;
    if (!blocked_all) continue;
    // A key whose sweep strands attached-later material is no key: only the key could
    // take that material, and it does not touch it.
    if (stranded_cells(piece, in_piece, d1) > 0) continue;
    const double sc = score(piece, in_piece, candidate_box_excess(in_piece));
    out.push_back({{std::move(piece), d1}, sc});
  }
  // With a build volume the keys are ranked too (the box comes first); without one they
  // stay in the order drawn: the restarts give the variety.
  if (has_limit_)
    std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
}

void Extractor::next_candidates(const std::vector<Piece>& pieces, int64_t target, std::vector<Candidate>& out) {
  const bool last_cut = int(pieces.size()) == o_.parts - 2;  // the piece before the base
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
  if (seeds.empty()) return;
  // Rank by accessibility and by how far the ray reaches (the sum of the two ranks; a
  // random fraction breaks ties).
  std::vector<double> reach(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) {
    std::vector<CellIndex> r;
    ray(seeds[i].s, seeds[i].d, r);
    reach[i] = double(r.size());
  }
  for (int criterion = 0; criterion < 2; ++criterion) {
    std::vector<size_t> order(seeds.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return criterion == 0 ? acc_[size_t(seeds[a].s)] < acc_[size_t(seeds[b].s)] : reach[a] < reach[b];
    });
    for (size_t i = 0; i < order.size(); ++i) seeds[order[i]].key += double(i);
  }
  for (Seed& seed : seeds) seed.key += rng_.uniform();
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.key < b.key; });
  if (int(seeds.size()) > knobs.seeds) seeds.resize(size_t(knobs.seeds));

  for (const Seed& seed : seeds) {
    if (timed_out()) break;  // the attempt ends at its next node (see expand())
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
    // Wrapping around the previous piece often cuts the remainder: what it cuts off comes
    // along (the remainder must stay one region for the pieces after this one).
    if (!remainder_connected(in_piece) && !absorb_cut_off(piece, in_piece, d, max_size)) continue;
    // S3: blocked in every other direction; along the previous piece's direction by the
    // remainder alone (it must not move out together with it). A direction that no
    // blocker/blockee pair can close is left to the exact test of S5.
    for (int q = 0; q < 6 && ok; ++q) {
      if (q == d) continue;
      const CellIndex contact = remainder_contact(piece, in_piece, q);
      bool by_prev = false;
      if (contact < 0 && q != prev.dir)
        for (CellIndex c : piece) {
          const CellIndex v = step(c, q);
          by_prev = by_prev || (v >= 0 && label_[size_t(v)] == prev_label);
        }
      if (contact >= 0) {
        below(anchor(contact, q), d, forbid);
        if (forbid[size_t(seed.s)]) ok = false;
      } else if (!by_prev) {
        block_along(piece, in_piece, forbid, q, d, max_size);
      }
    }
    if (!ok) continue;
    for (CellIndex c : piece)
      if (forbid[size_t(c)]) ok = false;
    if (!ok) continue;
    // S4: grow (a few random growths per seed), then confirm; S5: the exact local test.
    const std::vector<CellIndex> base = piece;
    const std::vector<uint8_t> in_base = in_piece;
    for (int v = 0; v < knobs.variants; ++v) {
      if (v > 0) {
        piece = base;
        in_piece = in_base;
      }
      // Every size between min_fill and max of the growth is a candidate: keep the best.
      double best = INFINITY;
      std::vector<CellIndex> best_piece;
      // Large pieces are tested at about 16 sizes, not at every step (each test walks the
      // piece and the group's cells).
      const size_t stride = size_t(std::max<int64_t>(1, target / 16));
      size_t tested = 0;
      auto consider = [&] {
        if (double(piece.size()) < knobs.min_fill(target, last_cut) * double(target)) return;
        if (tested > 0 && piece.size() < tested + stride) return;
        tested = piece.size();
        if (!piece_connected(piece, in_piece)) return;
        if (!box_fits(piece)) return;
        if (!local_test(pieces, piece, in_piece)) return;
        // Before the base: what remains is the last part, so it must fit as well (or miss by
        // so little that repair_base can gather it).
        const double excess = candidate_box_excess(in_piece);
        if (last_cut && excess > knobs.near_excess) return;
        const double sc = score(piece, in_piece, excess) + knobs.size_weight * std::abs(double(int64_t(piece.size()) - target)) +
                          knobs.strand_weight * double(stranded_cells(piece, in_piece, d));
        if (sc < best) {
          best = sc;
          best_piece = piece;
        }
      };
      // The remainder is still connected: S2 checked it, block_along and expand keep it so.
      consider();
      expand(piece, in_piece, forbid, d, max_size, max_size, consider);
      if (best < INFINITY) out.push_back({{std::move(best_piece), d}, best});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
}

}  // namespace interlock::detail
