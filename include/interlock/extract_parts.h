// extract_parts.h — stage 6: recursive interlocking extraction on the internal voxels
// (paper §5 step 1, after Song, Fu, Cohen-Or 2012; ALGORITHM.md §2).
//
// In:  the grid dims and the internal cells. The pieces are made in the largest
//      face-connected component; other internal cells stay unassigned (attached later).
// Out: a PartLayout over the same grid: parts 1..n in disassembly order (1 = the key) with
//      their removal directions; cells outside the domain stay 0. Every result has passed
//      verify_interlocking (group size as asked, build volume as asked) before it is
//      returned.
// Method per piece (P12): a seed where the piece can leave along its direction, blocked by
// its predecessor; blocker/blockee pairs and shortest paths make it blocked in the other
// directions, anchors keep it blocked while it grows by accessibility-weighted random
// growth; every size on the way (from a fraction of the target to 1 + size_tolerance of
// it) is a candidate if it passes the exact local test C_j^K (the group's blocking graph:
// the remainder reachable from the new piece in all six directions), is connected and
// leaves a connected remainder.
// Search: candidates are ranked by how compact they leave the remainder (new surface, and
// above all new thin "wire" cells that could never block a later piece); a depth-first
// search tries the best few per piece and backtracks, restarts draw new keys; two such
// searches run side by side and the one that finds a layout with less work wins. The piece
// sizes are then evened out by single-voxel moves between neighbouring parts, each kept
// only if the verifier still passes. The last part (the base holding the others) may stay
// larger than the rest.
// Fails: ErrorCode::NoSolution with a hint.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/material_boxes.h"
#include "interlock/parts.h"
#include "interlock/result.h"
#include "interlock/search_clock.h"

namespace interlock {

/// Independent searches run side by side (extract_parts): each has the whole budget and its
/// own seed; the layout found after the least counted work is kept. A fixed number, not the
/// machine's cores: the parts are the same on every machine (one core runs them in turn).
/// Table 1's Duck needed 4 to 22 restarts of one search (3 seeds): a second lane halves the
/// expected work on two cores.
constexpr int kSearchLanes = 2;
/// Lane l's seed (lane 0 has the seed itself): a search with one lane and this seed is that
/// lane's search.
uint64_t lane_seed(uint64_t seed, int lane);

struct ExtractOptions {
  int parts = 6;                              ///< n
  int group_size = 3;                         ///< K of the local test (3 = recursive)
  std::array<int, 3> build_volume{0, 0, 0};   ///< per part, in voxels, any axis order; 0 = none
  /// Instead of whole voxels against `build_volume`: per cell, the box its finished part
  /// will need (in voxel units, cell (x, y, z) spanning [x, x+1] x ...: the cell's material
  /// and the boundary voxels expected to join it), and the build volume in voxel units.
  /// A part fits when the union of its cells' boxes does (material_boxes.h).
  const std::vector<MaterialBox>* reach = nullptr;
  std::array<double, 3> build_volume_reach{0, 0, 0};
  /// Per cell: material the parts are not made from (boundary voxels, internal voxels of
  /// the smaller regions), attached to them afterwards. When given, a piece whose sweep
  /// holds such a cell it cannot take along (one that no path through its sweep joins to it
  /// or to an earlier piece: a lug beyond a bolt hole; the attachment could give it only to
  /// this piece or an earlier one, which it does not touch) is never a key, and any other
  /// such piece is tried after those that strand nothing (SearchKnobs::strand_weight per
  /// stranded cell on its score).
  const std::vector<uint8_t>* attached_later = nullptr;
  uint64_t seed = 1;
  int max_restarts = 5000;                    ///< whole restarts before giving up
  double time_limit_s = 20;                   ///< budget in search seconds (search_clock.h)
  SearchClock* clock = nullptr;               ///< where the work is counted (own clock if null)
  /// The "no layout found in X s" message counts from this reading of `clock` (the part
  /// count's first round, when make_parts runs several); negative: from this call's start.
  double report_since_s = -1;
  /// The wall clock's safety net (search_clock.h): the search also stops after this many
  /// times its budget per lane, plus a second, of wall time. 0 = no net (tests that compare
  /// runs under outside load: the counted budget alone stops them).
  double wall_cap_factor = kSearchWallCapFactor;
  int lanes = kSearchLanes;                   ///< independent searches side by side (>= 1)
  double beta = 3;                            ///< growth sharpness (P12: 1..6)
  double size_tolerance = 0.15;               ///< a piece may exceed its target by this fraction;
                                              ///< balancing aims at mean * (1 ± this)
};

struct ExtractResult {
  PartLayout layout;
  int restarts = 0;
  int64_t excluded_cells = 0;  ///< internal cells outside the largest connected component (left unassigned)
  double seconds = 0;          ///< wall clock (reported only)
  int balance_moves = 0;       ///< voxels moved between parts after the search to even sizes
  double size_ratio = 0;       ///< largest / smallest part, after balancing
};

Result<ExtractResult> extract_parts(const std::array<int, 3>& dims, const std::vector<uint8_t>& internal,
                                    const ExtractOptions& options);

/// What extract_parts checks before it searches (two internal voxels per part, and a
/// cover of them by the build volume within parts + 1 boxes), counted on options.clock:
/// an error here is the one extract_parts would return at once.
Status check_room_for_parts(const std::array<int, 3>& dims, const std::vector<uint8_t>& internal,
                            const ExtractOptions& options);

}  // namespace interlock
