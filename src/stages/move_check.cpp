// move_check.cpp — the local part of verify_interlocking's checks for one voxel's move.
#include "stages/move_check.h"

#include <algorithm>

namespace interlock::detail {

bool MoveCheck::breaks(const PartLayout& layout, CellIndex c, PartId from, PartId to, int64_t from_size) {
  const int n = layout.part_count;
  // `to` gains c: c must touch it. `from` loses c: what is left must stay one region.
  bool touches_to = false;
  CellIndex start = -1;
  for (int d = 0; d < 6; ++d) {
    const CellIndex q = layout.neighbour(c, d);
    if (q < 0) continue;
    touches_to = touches_to || layout.labels[size_t(q)] == to;
    if (start < 0 && layout.labels[size_t(q)] == from) start = q;
  }
  if (!touches_to) return true;
  if (start < 0) return false;  // no cell of `from` next to c: the verifier judges
  stamp_.resize(layout.labels.size(), 0);
  if (++stamp_value_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_value_ = 1;
  }
  queue_.assign(1, start);
  stamp_[size_t(start)] = stamp_value_;
  for (size_t h = 0; h < queue_.size(); ++h)
    for (int d = 0; d < 6; ++d) {
      const CellIndex q = layout.neighbour(queue_[h], d);
      if (q >= 0 && layout.labels[size_t(q)] == from && stamp_[size_t(q)] != stamp_value_) {
        stamp_[size_t(q)] = stamp_value_;
        queue_.push_back(q);
      }
    }
  if (int64_t(queue_.size()) != from_size - 1) return true;
  // Straight-line removal (parts 1..n-1 along their directions, the earlier ones gone):
  // `to` must leave past no later part ahead of c, and no earlier part k < to may have c
  // ahead of one of its cells along its own direction.
  if (to < n) {
    const int dir = layout.directions[size_t(to - 1)];
    if (dir < 0 || dir > 5) return true;  // the verifier's "has no removal direction"
    for (CellIndex q = layout.neighbour(c, dir); q >= 0; q = layout.neighbour(q, dir))
      if (layout.labels[size_t(q)] > to) return true;
  }
  for (int dir = 0; dir < 6; ++dir)
    for (CellIndex q = layout.neighbour(c, dir ^ 1); q >= 0; q = layout.neighbour(q, dir ^ 1)) {
      const PartId k = layout.labels[size_t(q)];
      if (k > 0 && k < to && layout.directions[size_t(k - 1)] == dir) return true;
    }
  return false;
}

}  // namespace interlock::detail
