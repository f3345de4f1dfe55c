// extract_parts.cpp — Song, Fu, Cohen-Or 2012 piece extraction as ALGORITHM.md §2 gives it.
#include "interlock/extract_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <atomic>
#include <numeric>
#include <string>

#include "detail/voxel_components.h"
#include "interlock/parallel.h"
#include "interlock/verify_interlocking.h"
#include "stages/balance_parts.h"
#include "stages/extractor.h"
#include "stages/gather_base.h"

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
  const int64_t budget = knobs.node_budget > 0 ? knobs.node_budget : 30 * int64_t(n);
  // Depth-first search (ALGORITHM.md §2.6, deepened): level j holds the ranked candidates
  // for piece j; when level j runs out (or has tried `branch` of them), piece j-1 takes its
  // next candidate. The node budget bounds one attempt; then a restart draws new keys.
  std::vector<std::vector<Candidate>> levels(1);
  std::vector<size_t> tried(1, 0);
  accessibility();
  auto target_for = [&](int left) { return remaining / left; };
  key_candidates(target_for(n), levels[0]);
  auto undo_to = [&](size_t count) {
    while (pieces.size() > count) {
      for (CellIndex c : pieces.back().cells) label_[size_t(c)] = 0;
      remaining += int64_t(pieces.back().cells.size());
      pieces.pop_back();
    }
  };
  for (int64_t nodes = 0; !levels.empty();) {
    if (timed_out() || nodes >= budget) return false;
    const size_t level = levels.size() - 1;  // the piece being chosen is level + 1
    undo_to(level);
    const size_t limit = level == 0 ? levels[0].size() : std::min(levels[level].size(), size_t(knobs.branch));
    if (tried[level] >= limit) {
      levels.pop_back();
      tried.pop_back();
      continue;
    }
    Piece p = levels[level][tried[level]++].piece;
    ++nodes;
    for (CellIndex c : p.cells) label_[size_t(c)] = int16_t(level + 1);
    remaining -= int64_t(p.cells.size());
    pieces.push_back(std::move(p));
    // What remains must still be coverable by the boxes of the parts still to come: a
    // greedy cover by fitting windows that needs more than `cover_slack` extra boxes ends
    // this branch (the cover is no proof either way; it is a cheap look ahead).
    if (has_limit_ && knobs.cover_slack >= 0 && int(pieces.size()) < n - 1) {
      const int left = n - int(pieces.size());
      std::vector<uint8_t> rest(size_t(cells_), 0);
      for (int64_t c = 0; c < cells_; ++c) rest[size_t(c)] = label_[size_t(c)] == 0;
      if (window_cover(std::move(rest), left + knobs.cover_slack) > left + knobs.cover_slack) continue;
    }
    if (int(pieces.size()) == n - 1) {
      // The last piece is what remains: it must be one piece that fits the printer.
      Piece last;
      for (int64_t c = 0; c < cells_; ++c)
        if (label_[size_t(c)] == 0) last.cells.push_back(CellIndex(c));
      bool fits_now = !last.cells.empty() && box_fits(last.cells);
      if (!fits_now && !last.cells.empty() && knobs.near_excess > 0 &&
          box_excess(std::vector<uint8_t>(size_t(cells_), 0)) <= knobs.near_excess &&
          repair_base(pieces, last.cells))
        fits_now = true;
      if (fits_now) {
        for (CellIndex c : last.cells) label_[size_t(c)] = int16_t(n);
        pieces.push_back(std::move(last));
        return true;
      }
      continue;
    }
    accessibility();
    levels.emplace_back();
    tried.push_back(0);
    next_candidates(pieces, target_for(n - int(pieces.size())), levels.back());
  }
  return false;
}

int Extractor::window_cover(std::vector<uint8_t> mask, int at_most, bool with_slabs) {
  if (!has_limit_) return 0;
  // With slabs: the slab cover first (the octants of a ball), then the greedy one (the
  // largest windows first: ragged shapes); the better of the two.
  int slabs = at_most + 1;
  if (with_slabs) {
    slabs = guillotine_window_cover(dims_, mask, box_, limit_, slack_);
    // 70-80 ns per grid cell measured (BM_WindowCover, balls of 12^3 to 24^3 cells, beside
    // another build): about a unit.
    clock_->add(cells_);
    if (slabs <= at_most) return slabs;
  }
  const int cover = greedy_window_cover(dims_, std::move(mask), box_, limit_, slack_, at_most);
  // A scan of the grid per window, and the last one: 30-48 ns per cell measured (grids of
  // 12^3 to 24^3), about half a unit.
  clock_->add(cells_ / 2 * (cover + 1));
  return std::min(cover, slabs);
}

bool Extractor::repair_base(std::vector<Piece>& pieces, std::vector<CellIndex>& base) {
  const int n = o_.parts;
  PartLayout layout;
  layout.dims = dims_;
  layout.part_count = n;
  layout.labels.assign(size_t(cells_), 0);
  layout.solid.assign(domain_.begin(), domain_.end());
  layout.directions.assign(size_t(n), -1);
  for (size_t k = 0; k < pieces.size(); ++k) {
    layout.directions[k] = int8_t(pieces[k].dir);
    for (CellIndex c : pieces[k].cells) layout.labels[size_t(c)] = PartId(k + 1);
  }
  for (CellIndex c : base) layout.labels[size_t(c)] = PartId(n);
  GatherLimits limits;
  limits.limit = limit_;
  limits.slack = slack_;
  limits.group_size = o_.group_size;
  limits.max_cells = knobs.repair_cells;
  limits.clock = clock_;
  if (!gather_base(layout, PartId(n), box_, limits)) return false;
  for (Piece& p : pieces) p.cells.clear();
  base.clear();
  for (int64_t c = 0; c < cells_; ++c) {
    const int l = layout.labels[size_t(c)];
    if (l == 0) continue;
    if (l == n) {
      base.push_back(CellIndex(c));
    } else {
      label_[size_t(c)] = int16_t(l);
      pieces[size_t(l - 1)].cells.push_back(CellIndex(c));
    }
  }
  return true;
}

}  // namespace detail


namespace {

/// The checks before the search: enough internal voxels for the count, and a look-ahead
/// cover of them within the parts (and the slack) of the build volume.
Status room_for_parts(detail::Extractor& ex, const std::vector<uint8_t>& internal, const ExtractOptions& options) {
  const int64_t domain = std::count(internal.begin(), internal.end(), uint8_t(1));
  if (options.parts < 2) return make_error(ErrorCode::InvalidArgument, "--parts must be at least 2");
  if (options.group_size < 3) return make_error(ErrorCode::InvalidArgument, "--group-size must be at least 3");
  if (domain < 2 * options.parts)
    return make_error(ErrorCode::NoSolution, std::to_string(domain) + " internal voxels are too few for " +
                                                 std::to_string(options.parts) +
                                                 " parts; use fewer parts or a finer grid (--resolution)");
  // A volume whose internal voxels a greedy cover needs far more boxes for than there
  // are parts has no layout the look-ahead would let through: fail now, so that the
  // automatic count goes on to more parts at once.
  if (ex.knobs.cover_slack >= 0) {
    const int at_most = options.parts + ex.knobs.cover_slack;
    if (const int cover = ex.window_cover(internal, at_most, true); cover > at_most)
      return make_error(ErrorCode::NoSolution, "the internal voxels need more than " + std::to_string(at_most) +
                                                   " boxes of the build volume (a greedy or a slab cover); try more parts " +
                                                   "(--parts), a larger build volume or a finer grid (--resolution)");
  }
  return Ok{};
}

}  // namespace

uint64_t lane_seed(uint64_t seed, int lane) {
  return lane == 0 ? seed : seed ^ (0x6c616e6500000000ull + uint64_t(lane) * 0x9e3779b97f4a7c15ull);
}

Status check_room_for_parts(const std::array<int, 3>& dims, const std::vector<uint8_t>& internal_cells,
                            const ExtractOptions& options) {
  const std::vector<uint8_t> internal = detail::largest_component(dims, internal_cells);
  detail::Extractor ex(dims, internal, options);
  return room_for_parts(ex, internal, options);
}

Result<ExtractResult> extract_parts(const std::array<int, 3>& dims, const std::vector<uint8_t>& internal_cells,
                                    const ExtractOptions& options) {
  Stopwatch watch;
  const int64_t cells = int64_t(dims[0]) * dims[1] * dims[2];
  // The pieces grow in one face-connected volume; smaller islands of internal voxels are
  // left out here and attached later like boundary voxels.
  const std::vector<uint8_t> internal = detail::largest_component(dims, internal_cells);
  const int64_t domain = std::count(internal.begin(), internal.end(), uint8_t(1));
  SearchClock own_clock;
  SearchClock& clock = options.clock ? *options.clock : own_clock;
  ExtractOptions checked = options;
  checked.clock = &clock;
  const double checks_started = clock.seconds();
  {
    detail::Extractor ex(dims, internal, checked);
    if (Status st = room_for_parts(ex, internal, checked); !st) return st.error();
  }
  VerifyOptions verify;
  verify.group_size = options.group_size;
  if (options.reach && options.build_volume_reach[0] > 0) {
    verify.material = options.reach;  // the cells' boxes, in voxel units like the limit
    verify.build_volume_mm = options.build_volume_reach;
  } else {
    verify.build_volume = options.build_volume;
  }
  auto layout_of = [&](const std::vector<detail::Piece>& pieces) {
    PartLayout layout;
    layout.dims = dims;
    layout.part_count = options.parts;
    layout.labels.assign(size_t(cells), 0);
    layout.solid = internal;
    layout.directions.assign(size_t(options.parts), -1);
    for (size_t k = 0; k < pieces.size(); ++k) {
      for (CellIndex c : pieces[k].cells) layout.labels[size_t(c)] = PartId(k + 1);
      layout.directions[k] = int8_t(pieces[k].dir);
    }
    return layout;
  };
  // Independent searches (lanes), each with its own seed and its own counted clock and the
  // whole budget, side by side on the cores. The layout kept is the one found after the
  // least counted work (ties to the lower lane), which is the same on any machine, with
  // any number of cores: a lane stops once another has found a layout with less work (it
  // could not be kept), and nothing else it does depends on the others. Lane 0 is the
  // search one lane alone would make.
  struct Lane {
    bool found = false;
    PartLayout layout;
    int restart = 0;
    int64_t units = 0;  // counted work at the layout found, or in all
    double spent = 0;
    bool wall_capped = false;
  };
  std::vector<Lane> lanes(size_t(std::max(1, options.lanes)));
  const double budget = std::max(0.0, options.time_limit_s - (clock.seconds() - checks_started));
  std::atomic<double> cutoff{INFINITY};
  parallel_for(lanes.size(), [&](size_t l) {
    SearchClock lane_clock;
    ExtractOptions o = options;
    o.clock = &lane_clock;
    o.time_limit_s = budget;
    o.seed = lane_seed(options.seed, int(l));
    detail::Extractor ex(dims, internal, o);
    ex.cutoff = &cutoff;
    Lane& lane = lanes[l];
    for (int restart = 0; restart <= options.max_restarts && !ex.timed_out(); ++restart) {
      std::vector<detail::Piece> pieces;
      if (!ex.attempt(pieces)) continue;
      PartLayout layout = layout_of(pieces);
      // Every result passes the independent verifier before it leaves this stage.
      if (!verify_interlocking(layout, verify).ok) continue;
      lane.found = true;
      lane.layout = std::move(layout);
      lane.restart = restart;
      break;
    }
    lane.units = lane_clock.units();
    lane.spent = ex.spent();
    lane.wall_capped = ex.wall_capped();
    if (lane.found)  // the cutoff is the least work any lane found a layout with
      for (double now = cutoff.load(); lane.spent < now && !cutoff.compare_exchange_weak(now, lane.spent);) {
      }
  });
  const Lane* kept = nullptr;
  for (const Lane& lane : lanes)
    if (lane.found && (!kept || lane.units < kept->units)) kept = &lane;
  if (kept) {
    // The lanes ran side by side: the run took the kept lane's work.
    clock.add(kept->units);
    ExtractResult out;
    out.layout = kept->layout;
    PartLayout& layout = out.layout;
    // The search accepts pieces well below their target (SearchKnobs::min_fill); even the
    // sizes out by single voxel moves, each one verified.
    Rng balance_rng(lane_seed(options.seed, int(kept - lanes.data())) ^ 0x62616c616e6365ull);
    const detail::BalanceStats stats = detail::balance_parts(layout, verify, options.size_tolerance, balance_rng,
                                                             std::min<int64_t>(20 * domain + 1000, 4000000 / domain));
    out.balance_moves = stats.moves;
    out.size_ratio = stats.ratio_after;
    out.restarts = kept->restart;
    out.excluded_cells = std::count(internal_cells.begin(), internal_cells.end(), uint8_t(1)) - domain;
    out.seconds = watch.seconds();
    return out;
  }
  int64_t units = 0;
  bool wall_capped = false;
  double spent = 0;
  for (const Lane& lane : lanes) {
    units = std::max(units, lane.units);
    spent = std::max(spent, lane.spent);
    wall_capped = wall_capped || lane.wall_capped;
  }
  clock.add(units);
  char took[32];
  // The counted seconds, not the wall clock's: the message lands in assembly.json's
  // part-count log, which must be byte-identical from run to run. With report_since_s, all
  // of the count's rounds (a 5 s count said "1.1 s", its last round's).
  if (options.report_since_s >= 0) spent = clock.seconds() - options.report_since_s;
  std::snprintf(took, sizeof took, "%.1f", spent);
  return make_error(ErrorCode::NoSolution,
                    "no interlocking layout of " + std::to_string(options.parts) + " parts found in " + took +
                        " s" + (wall_capped ? " (stopped by the wall clock: this machine is far slower than the search's budget assumes)" : "") +
                        "; try fewer parts (--parts), a finer grid " +
                        "(--resolution), a larger --group-size, or another --seed");
}

}  // namespace interlock
