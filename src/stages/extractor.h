// extractor.h — the extraction state and its steps (private to src/stages): one attempt
// of Song 2012's piece-by-piece extraction over the internal voxels (ALGORITHM.md §2).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "interlock/extract_parts.h"
#include "interlock/random.h"
#include "interlock/timer.h"

namespace interlock::detail {

constexpr int kPairsSearched = 50;  // N_b1: nearest blocker/blockee pairs (P12)
constexpr int kPairsKept = 10;      // N_b2: kept by lowest blockee accessibility (P12)
constexpr int kSeedCandidates = 20; // candidate seeds per piece (P12 keeps 10)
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
  bool attempt(std::vector<Piece>& pieces);

  bool timed_out() const { return watch_.seconds() > o_.time_limit_s; }

 private:
  CellIndex step(CellIndex c, int d) const {
    int q[3] = {c % dims_[0], (c / dims_[0]) % dims_[1], c / (dims_[0] * dims_[1])};
    q[d >> 1] += (d & 1) ? -1 : 1;
    if (q[d >> 1] < 0 || q[d >> 1] >= dims_[size_t(d >> 1)]) return -1;
    return (q[2] * dims_[1] + q[1]) * dims_[0] + q[0];
  }
  bool in_r(CellIndex c) const { return c >= 0 && label_[size_t(c)] == 0; }
  /// A remainder cell (not in the piece) right next to the piece along e, or -1: the
  /// contact that blocks the piece along e.
  CellIndex remainder_contact(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece, int e) const {
    for (CellIndex c : piece) {
      const CellIndex q = step(c, e);
      if (in_r(q) && !in_piece[size_t(q)]) return q;
    }
    return -1;
  }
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

  void accessibility();

  /// Adds the remainder cells on the +d ray of every member (removability along d).
  void close_under_rays(std::vector<CellIndex>& set, std::vector<uint8_t>& in_set, int d) const;

  bool box_fits(const std::vector<CellIndex>& set) const;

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

  /// Whether removing `c` (already marked in `removed`) keeps its remaining face neighbours
  /// joined inside its 3x3x3 block: 1 yes (then the remainder stays connected), -1 unknown.
  int locally_connected_without(CellIndex c, const std::vector<uint8_t>& removed);
  /// Marks `cells` in `in_set` if the remainder minus `in_set` stays connected (it must be
  /// connected before); otherwise leaves `in_set` unchanged and returns false.
  bool removal_keeps_remainder_connected(const std::vector<CellIndex>& cells, std::vector<uint8_t>& in_set);
  /// Whether the remainder minus `in_set` is non-empty and face-connected.
  bool remainder_connected(const std::vector<uint8_t>& in_set);

  /// Shortest path (BFS) through remainder cells not `blocked`, from any `sources` cell to
  /// `goal`; the cells of the path not in `sources`, or empty when there is none.
  std::vector<CellIndex> path_to(const std::vector<CellIndex>& sources, CellIndex goal,
                                 const std::vector<uint8_t>& blocked);

  /// Makes the piece blocked along q: the best blocker/blockee pair (b joins the piece, its
  /// neighbour c = b + q stays in the remainder) by a shortest path, closed under rays
  /// along the exit d; adds q's anchor to the forbidden set. False when no pair works.
  bool block_along(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, std::vector<uint8_t>& forbid,
                   int q, int d, int64_t max_size);

  /// Accessibility-weighted random growth towards `target` cells (P12 step K5).
  void expand(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, const std::vector<uint8_t>& forbid,
              int d, int64_t target, int64_t max_size);

  /// Exact local test C_j^K on the group {previous K-2 pieces, the candidate, the rest}:
  /// in every direction the rest is reachable from the candidate in the group's blocking
  /// graph (ALGORITHM.md §1.6), and the candidate leaves along d.
  bool local_test(const std::vector<Piece>& pieces, const std::vector<uint8_t>& in_piece) const;

  /// Whether the piece is one face-connected set.
  bool piece_connected(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece);

  // --- the key (P12 K1..K6) ----------------------------------------------------------------
  bool extract_key(int64_t target, Piece& out);

  // --- the next pieces (P12 S1..S5) --------------------------------------------------------
  bool extract_next(const std::vector<Piece>& pieces, int64_t target, Piece& out);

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

}  // namespace interlock::detail
