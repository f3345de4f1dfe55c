// extract_parts.cpp — Song, Fu, Cohen-Or 2012 piece extraction as ALGORITHM.md §2 gives it.
#include "interlock/extract_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "detail/voxel_components.h"
#include "interlock/verify_interlocking.h"
#include "stages/extractor.h"

namespace interlock {
namespace detail {

bool Extractor::attempt(std::vector<Piece>& pieces) {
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

bool Extractor::extract_key(int64_t target, Piece& out) {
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
    for (int e = 0; e < 6 && blocked_all; ++e)
      if (e != d1) blocked_all = remainder_contact(piece, in_piece, e) >= 0;
    if (!blocked_all) continue;
    out.cells = std::move(piece);
    out.dir = d1;
    return true;
  }
  return false;
}

bool Extractor::extract_next(const std::vector<Piece>& pieces, int64_t target, Piece& out) {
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

}  // namespace detail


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
  detail::Extractor ex(dims, internal, options);
  VerifyOptions verify;
  verify.group_size = options.group_size;
  verify.build_volume = options.build_volume;
  for (int restart = 0; restart <= options.max_restarts && !ex.timed_out(); ++restart) {
    std::vector<detail::Piece> pieces;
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
