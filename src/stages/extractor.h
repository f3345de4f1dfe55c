// extractor.h — the extraction state and its steps (private to src/stages): one attempt
// of Song 2012's piece-by-piece extraction over the internal voxels (ALGORITHM.md §2).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "interlock/extract_parts.h"
#include "interlock/random.h"
#include "interlock/search_clock.h"
#include "interlock/timer.h"

namespace interlock::detail {

constexpr int kPairsSearched = 50;  // N_b1: nearest blocker/blockee pairs (P12)
constexpr int kPairsKept = 10;      // N_b2: kept by lowest blockee accessibility (P12)
constexpr int kKeyTries = 40;

struct Piece {
  std::vector<CellIndex> cells;
  int dir = -1;
};

/// A piece that passed every test of its step, with its ranking score (lower is better).
struct Candidate {
  Piece piece;
  double score = 0;
};

/// Search knobs (internal; tuned on the Table 1 volumes, see README "Extraction").
struct SearchKnobs {
  int key_candidates = 6;   // valid keys collected per attempt
  int branch = 3;           // candidates tried per level before backtracking further
  int variants = 2;         // random growths per seed
  int seeds = 40;           // seeds examined per piece
  // A piece has at least this fraction of its target size; balance_parts() evens the sizes
  // afterwards. Small pieces need the slack (a hook is a whole voxel); large ones do not,
  // and there the ranking would otherwise favour small pieces (less new surface).
  double min_fill_small = 0.3;  // targets up to small_target voxels
  double min_fill_large = 0.7;
  int64_t small_target = 60;
  double min_fill_last = 0.5;   // small targets: the last piece carved (before the base)
  double min_fill(int64_t target, bool last_cut) const {
    if (target > small_target) return min_fill_large;
    return last_cut ? min_fill_last : min_fill_small;
  }
  double noise = 1.0;       // random share of the ranking score
  int64_t node_budget = 0;  // pieces placed per attempt before a restart (0: 30 n)
  double size_weight = 0.5; // score per voxel away from the target size
  double thin_weight = 10;  // score per thin remainder cell next to the piece
  double box_weight = 30;   // score per voxel the remainder overshoots the build volume
  double box_face_bonus = 1;  // growth weight factor 1 + this on the remainder's box faces
  // A base at most this far over the volume (voxels, summed over the sorted axes) is
  // repaired (repair_base), moving at most repair_cells cells; 0 turns the repair off.
  // Measured on the ball, 200 mm into 170 mm at resolution 18, 3 parts, 4 s: 1 of 8 seeds
  // found a layout without the repair, 4 of 8 with it.
  double near_excess = 3;
  // With a build volume, a piece whose remainder a greedy window cover needs more than this
  // many boxes beyond the parts left is not descended into; negative turns it off.
  // Table 1, 3 seeds (successes, median search s): off 1/2 16.1, 1/2 16.6, 2/2 21.6 on
  // Duck, Rabbit, Buddha head; 0: 2/3 4.2, 2/3 4.3, 3/3 9.6; 1: 3/3 2.4, 3/3 4.7, 3/3 3.1;
  // 2: 2/3 2.8, 3/3 4.9, 3/3 7.6.
  int cover_slack = 1;
  int64_t repair_cells = 40;
  // Score per attached-later cell the piece's sweep strands (Extractor::stranded_cells):
  // the attachment could not place it, so such a candidate comes after the others.
  double strand_weight = 30;
};

class Extractor {
 public:
  Extractor(const std::array<int, 3>& dims, const std::vector<uint8_t>& domain, const ExtractOptions& o)
      : dims_(dims), domain_(domain), o_(o), rng_(o.seed ^ 0x6578747261637400ull),
        clock_(o.clock ? o.clock : &own_clock_), start_(clock_->seconds()) {
    cells_ = int64_t(dims[0]) * dims[1] * dims[2];
    stamp_.assign(size_t(cells_), 0);
    // Each cell's coordinates, so that step() and coord() need no division (the search's
    // inner loops walk neighbours millions of times).
    xyz_.resize(size_t(cells_));
    for (int64_t c = 0; c < cells_; ++c)
      xyz_[size_t(c)] = {int32_t(c % dims[0]), int32_t((c / dims[0]) % dims[1]), int32_t(c / (int64_t(dims[0]) * dims[1]))};
    stride_ = {1, dims[0], dims[0] * dims[1]};
    // step() as a table: one load instead of a coordinate test per call (the searches'
    // breadth-first loops take most of their time there).
    neighbour_.resize(size_t(cells_) * 6);
    for (int64_t c = 0; c < cells_; ++c)
      for (int d = 0; d < 6; ++d) {
        const int a = d >> 1, v = xyz_[size_t(c)][size_t(a)];
        CellIndex q = -1;
        if (d & 1) {
          if (v > 0) q = CellIndex(c - stride_[size_t(a)]);
        } else if (v + 1 < dims_[size_t(a)]) {
          q = CellIndex(c + stride_[size_t(a)]);
        }
        neighbour_[size_t(c) * 6 + size_t(d)] = q;
      }
    // locally_connected_without()'s 3x3x3 block: the index offsets of its 27 cells and, per
    // cell, which of them are in the grid (the centre left out).
    block_.assign(size_t(cells_), 0);
    for (int i = 0; i < 27; ++i)
      block_offset_[size_t(i)] = CellIndex((i / 9 - 1) * stride_[2] + ((i / 3) % 3 - 1) * stride_[1] + (i % 3 - 1));
    for (int64_t c = 0; c < cells_; ++c)
      for (int i = 0; i < 27; ++i) {
        const int x = xyz_[size_t(c)][0] + i % 3 - 1, y = xyz_[size_t(c)][1] + (i / 3) % 3 - 1,
                  z = xyz_[size_t(c)][2] + i / 9 - 1;
        if (i != 13 && x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2])
          block_[size_t(c)] |= 1u << i;
      }
    const bool reach = o.reach && o.reach->size() == size_t(cells_) && o.build_volume_reach[0] > 0;
    for (int a = 0; a < 3; ++a) limit_[size_t(a)] = reach ? o.build_volume_reach[size_t(a)] : o.build_volume[size_t(a)];
    has_limit_ = limit_[0] > 0;
    slack_ = reach ? 1e-3 : 0;
    box_.resize(size_t(cells_));
    for (int64_t c = 0; c < cells_; ++c) {
      if (reach) {
        box_[size_t(c)] = (*o.reach)[size_t(c)];
      } else {
        const Vec3 q{double(c % dims[0]), double((c / dims[0]) % dims[1]), double(c / (int64_t(dims[0]) * dims[1]))};
        box_[size_t(c)] = {q, q + Vec3{1, 1, 1}};
      }
    }
  }

  /// One full attempt: a depth-first search over ranked candidates for each piece; all n
  /// pieces, or false.
  bool attempt(std::vector<Piece>& pieces);

  SearchKnobs knobs;
  const std::atomic<double>* cutoff = nullptr;

  /// With a build volume: how many fitting windows a greedy cover of `mask`'s cells takes
  /// (greedy_window_cover, at most `at_most` + 1), counted on the search clock; 0 without.
  /// `with_slabs`: the fewer of that and a slab cover (guillotine_window_cover). The check
  /// before the search uses both (a ball's octants); the look-ahead inside it the greedy
  /// cover alone: its stricter count steers the search (with both, the 300 mm MINI batch
  /// lost Duck's 12 parts at resolution 12 and ended at 20 on a finer grid).
  int window_cover(std::vector<uint8_t> mask, int at_most, bool with_slabs = false);

  /// Out of budget: the counted work (deterministic), or the wall clock's safety net, or
  /// past `cutoff` (another lane's success, in this lane's counted seconds: this lane can
  /// no longer be the one that is kept).
  bool timed_out() const {
    const double t = spent();
    return t > o_.time_limit_s || (cutoff && t > cutoff->load(std::memory_order_relaxed)) || wall_capped();
  }
  /// The lanes of extract_parts share the cores (on one core they run in turn): the cap
  /// is per lane.
  bool wall_capped() const {
    return o_.wall_cap_factor > 0 &&
           watch_.seconds() > o_.wall_cap_factor * std::max(1, o_.lanes) * o_.time_limit_s + 1;
  }
  /// The counted work spent so far, in search seconds (what messages report: it repeats).
  double spent() const { return clock_->seconds() - start_; }

 private:
  /// The face neighbour of c along d (+x, -x, +y, -y, +z, -z), or -1 outside the grid.
  CellIndex step(CellIndex c, int d) const { return neighbour_[size_t(c) * 6 + size_t(d)]; }
  bool in_r(CellIndex c) const { return c >= 0 && label_[size_t(c)] == 0; }
  /// Whether cells whose boxes unite to `b` fit the build volume (always without one).
  bool fits(const MaterialBox& b) const { return !has_limit_ || fits_build_volume(b, limit_, slack_); }
  int coord(CellIndex c, int a) const { return xyz_[size_t(c)][size_t(a)]; }
  /// Voxels by which the remainder minus the piece overshoots the build volume (sorted
  /// extents against sorted limits, summed); 0 without a build volume.
  double box_excess(const std::vector<uint8_t>& in_piece) const;
  /// The same for a candidate of the current level, right after accessibility(): from the
  /// remainder's cells sorted by each face of their boxes (extreme_), not a grid scan.
  double candidate_box_excess(const std::vector<uint8_t>& in_piece) const;
  double excess_of(const MaterialBox& b) const;
  /// Whether c lies on a face of the remainder's box (as of the last accessibility()).
  bool on_box_face(CellIndex c) const;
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

  /// The base (`base`, what the n-1 pieces leave) misses the volume by a little: its
  /// stray cells go to neighbouring pieces (gather_base). True when it then fits; label_,
  /// the pieces and `base` follow the moves.
  bool repair_base(std::vector<Piece>& pieces, std::vector<CellIndex>& base);

  /// Adds the remainder cells on the +d ray of every member (removability along d).
  void close_under_rays(std::vector<CellIndex>& set, std::vector<uint8_t>& in_set, int d) const;

  bool box_fits(const std::vector<CellIndex>& set) const;

  /// Cells reached from `start` through face neighbours that satisfy `inside`.
  template <class Inside>
  int64_t reach(CellIndex start, Inside&& inside) {
    const uint32_t s = next_stamp();
    std::vector<CellIndex>& queue = reach_queue_;  // kept: no allocation per call
    queue.assign(1, start);
    stamp_[size_t(start)] = s;
    for (size_t h = 0; h < queue.size(); ++h)
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = step(queue[h], d);
        if (q >= 0 && inside(q) && stamp_[size_t(q)] != s) {
          stamp_[size_t(q)] = s;
          queue.push_back(q);
        }
      }
    clock_->add(int64_t(queue.size()));
    return int64_t(queue.size());
  }

  /// The face neighbours of c in the remainder and not `removed`, into out; their count.
  int remaining_neighbours(CellIndex c, const std::vector<uint8_t>& removed, CellIndex out[6]) const;
  /// Whether removing `c` (already marked in `removed`) keeps its remaining face neighbours
  /// joined inside its 3x3x3 block: 1 yes (then the remainder stays connected), -1 unknown.
  int locally_connected_without(CellIndex c, const std::vector<uint8_t>& removed);
  /// Whether c's remaining face neighbours are joined through remainder cells not in
  /// `removed` (c itself is removed).
  bool neighbours_joined(CellIndex c, const std::vector<uint8_t>& removed);
  /// Marks `cells` in `in_set` if the remainder minus `in_set` stays connected (it must be
  /// connected before); otherwise leaves `in_set` unchanged and returns false.
  bool removal_keeps_remainder_connected(const std::vector<CellIndex>& cells, std::vector<uint8_t>& in_set);
  /// The remainder minus the piece falls apart: every region but the largest joins the
  /// piece (closed under rays along d) until one region remains. The remainder must be one
  /// region (the search keeps it so), so that every region touches the piece. False when
  /// none remains, the piece grows past max_size, or it does not settle in a few rounds.
  bool absorb_cut_off(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, int d, int64_t max_size);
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
  /// `on_growth` (if set) is called after every step that keeps the piece connected.
  void expand(std::vector<CellIndex>& piece, std::vector<uint8_t>& in_piece, const std::vector<uint8_t>& forbid,
              int d, int64_t target, int64_t max_size, const std::function<void()>& on_growth = {});

  /// Exact local test C_j^K on the group {previous K-2 pieces, the candidate, the rest}:
  /// in every direction the rest is reachable from the candidate in the group's blocking
  /// graph (ALGORITHM.md §1.6), and the candidate leaves along d.
  bool local_test(const std::vector<Piece>& pieces, const std::vector<CellIndex>& piece,
                  const std::vector<uint8_t>& in_piece) const;

  /// The cells of o_.attached_later that the piece sweeps over leaving along d and that no
  /// path through the sweep's such cells joins to the piece or to an earlier piece
  /// (ExtractOptions::attached_later); 0 without them.
  int64_t stranded_cells(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece, int d);

  /// Whether the piece is one face-connected set.
  bool piece_connected(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece);

  /// Ranking score of a finished candidate: how much the remainder's surface grows when the
  /// piece leaves it (a compact remainder keeps room to block the later pieces), plus noise.
  /// `excess`: box_excess(in_piece), which the caller has computed already.
  double score(const std::vector<CellIndex>& piece, const std::vector<uint8_t>& in_piece, double excess);

  // --- the key (P12 K1..K6) ----------------------------------------------------------------
  void key_candidates(int64_t target, std::vector<Candidate>& out);

  // --- the next pieces (P12 S1..S5) --------------------------------------------------------
  void next_candidates(const std::vector<Piece>& pieces, int64_t target, std::vector<Candidate>& out);

  std::array<int, 3> dims_;
  std::vector<std::array<int32_t, 3>> xyz_;  // per cell: x, y, z
  std::array<CellIndex, 3> stride_{0, 0, 0};
  std::vector<CellIndex> neighbour_;  // per cell, per direction: step()
  std::vector<uint32_t> block_;       // per cell: its 3x3x3 block's cells in the grid (bits)
  std::array<CellIndex, 27> block_offset_{};
  const std::vector<uint8_t>& domain_;
  ExtractOptions o_;
  Rng rng_;
  int64_t cells_ = 0;
  std::vector<int16_t> label_;
  std::vector<float> acc_;
  std::array<int, 3> r_lo_{0, 0, 0}, r_hi_{0, 0, 0};  // the remainder's box
  // As of the last accessibility(): the remainder's cells with a box, sorted by lo.x,
  // hi.x, lo.y, hi.y, lo.z, hi.z, each from its extreme inwards.
  std::array<std::vector<CellIndex>, 6> extreme_;
  std::vector<MaterialBox> box_;  // per cell: what it adds to its part's box (voxel units)
  std::array<double, 3> limit_{0, 0, 0};  // the build volume, voxel units
  bool has_limit_ = false;
  double slack_ = 0;
  std::vector<uint32_t> stamp_;
  uint32_t stamp_value_ = 0;
  std::vector<CellIndex> parent_;
  std::vector<int32_t> slot_;  // expand(): frontier slot of a cell, -1 when none
  std::vector<int8_t> owner_;  // neighbours_joined(): which search reached a cell
  std::vector<uint8_t> swept_;  // stranded_cells(): 1 in the sweep, 2 joined
  std::array<std::vector<CellIndex>, 6> join_queue_;  // neighbours_joined(): one search per neighbour
  std::vector<std::pair<CellIndex, int64_t>> regions_;  // absorb_cut_off(): lowest cell, size
  std::vector<CellIndex> region_queue_;  // absorb_cut_off(): the region being flooded
  std::vector<double> tree_;   // expand(): Fenwick tree of frontier weights
  std::vector<CellIndex> ray_scratch_;  // expand(): a frontier cell's ray
  std::vector<CellIndex> reach_queue_;  // reach()
  std::vector<CellIndex> sweep_, sweep_queue_;  // stranded_cells()
  std::vector<CellIndex> path_queue_;   // path_to()
  mutable std::vector<CellIndex> rays_scratch_;  // close_under_rays()
  SearchClock own_clock_;
  SearchClock* clock_;
  double start_ = 0;
  Stopwatch watch_;
};

}  // namespace interlock::detail
