// gather_base.h — a base that misses the build volume by a little (random growth leaves a
// few of its cells scattered about): its cells outside the best box that fits move to the
// neighbouring parts, each move checked by the exact verifier (private to src/stages).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/material_boxes.h"
#include "interlock/parts.h"
#include "interlock/search_clock.h"

namespace interlock::detail {

/// A window of grid cells [lo, hi) and how many cells of a mask it holds.
struct CellWindow {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  int64_t count = 0;
  bool contains(const std::array<int, 3>& dims, CellIndex c) const;
};

/// Every window holding cells of `mask` whose cells' boxes (`boxes`, per cell) fit `limit`
/// less `slack` in some axis order: from each start cell, the longest window per axis.
/// Most cells first, ties in a fixed order.
std::vector<CellWindow> fitting_windows(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                                        const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit,
                                        double slack);

/// The first window of fitting_windows' order that holds the cell `keep` (any window when
/// `keep` < 0), without sorting them all; false when there is none.
bool best_fitting_window(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                         const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack,
                         CellIndex keep, CellWindow& out);

/// A greedy cover of `mask`'s cells by fitting windows, the one with most cells first:
/// how many windows it takes, stopping at `at_most` + 1. Each window costs a scan of the
/// grid (the caller counts it).
int greedy_window_cover(const std::array<int, 3>& dims, std::vector<uint8_t> mask, const std::vector<MaterialBox>& boxes,
                        const std::array<double, 3>& limit, double slack, int at_most);

/// A guillotine cover of `mask`'s cells by fitting windows: slabs along a first axis, each
/// as long as its cells' boxes allow (greedy from the low end: the fewest slabs in one
/// dimension), each slab cut the same way along a second axis, each of those along the
/// third; the fewest windows over the six axis orders and the six ways the limits may lie.
/// Where the greedy cover's largest windows leave ragged remains (a ball: the greedy cover
/// takes more than 9 boxes where the eight octants fit), this finds the slab split. About
/// 70 ns per grid cell for all axis orders (BM_WindowCover).
int guillotine_window_cover(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask,
                            const std::vector<MaterialBox>& boxes, const std::array<double, 3>& limit, double slack);

struct GatherLimits {
  std::array<double, 3> limit{0, 0, 0};  ///< the build volume, in the boxes' units
  double slack = 0;                       ///< as fits_build_volume's
  int group_size = 3;
  int64_t max_cells = 40;  ///< a base with more cells outside its best window is left alone
  /// When set, the work is counted on it (the part search's clock): the window scan and
  /// each verifier call, so that a search that repairs often still stops by its budget.
  SearchClock* clock = nullptr;
};

/// Moves the cells of part `base` outside its best fitting window, farthest first, to a
/// neighbouring part (not 0, not the base) whose box still fits, keeping each move only
/// when verify_interlocking (without a volume) passes. True when every such cell moved:
/// the base then fits by construction. On false the layout is unchanged.
/// With `keep` >= 0, the best window that holds the cell `keep` (a cell that cannot go
/// anywhere else) is used instead.
bool gather_base(PartLayout& layout, PartId base, const std::vector<MaterialBox>& boxes, const GatherLimits& limits,
                 CellIndex keep = -1);

}  // namespace interlock::detail
