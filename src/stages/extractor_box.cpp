// extractor_box.cpp — how far what remains of the domain is from fitting the build
// volume, and where its box's faces are (the growth prefers them).
#include <algorithm>

#include "interlock/result.h"
#include "stages/extractor.h"

namespace interlock::detail {

double Extractor::box_excess(const std::vector<uint8_t>& in_piece) const {
  if (!has_limit_) return 0;
  MaterialBox b;
  for (int64_t c = 0; c < cells_; ++c)
    if (in_r(CellIndex(c)) && !in_piece[size_t(c)]) b.add(box_[size_t(c)]);
  return excess_of(b);
}

double Extractor::candidate_box_excess(const std::vector<uint8_t>& in_piece) const {
  if (!has_limit_) return 0;
  // The box's faces are each the first cell off the piece in that face's order: the same
  // minima and maxima as the grid scan (box_excess) finds.
  MaterialBox b;
  for (int f = 0; f < 6; ++f) {
    const int a = f >> 1;
    const std::vector<CellIndex>& order = extreme_[size_t(f)];
    auto it = std::find_if(order.begin(), order.end(), [&](CellIndex c) { return !in_piece[size_t(c)]; });
    if (it == order.end()) return 0;  // the piece takes the whole remainder
    if (f & 1)
      b.hi[a] = box_[size_t(*it)].hi[a];
    else
      b.lo[a] = box_[size_t(*it)].lo[a];
  }
#ifdef INTERLOCK_SANITIZED_BUILD
  INTERLOCK_ASSERT(excess_of(b) == box_excess(in_piece), "candidate_box_excess differs from the grid scan");
#endif
  return excess_of(b);
}

double Extractor::excess_of(const MaterialBox& b) const {
  if (b.empty()) return 0;
  std::array<double, 3> e{b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z}, w = limit_;
  std::sort(e.begin(), e.end());
  std::sort(w.begin(), w.end());
  double excess = 0;
  for (int a = 0; a < 3; ++a) excess += std::max(0.0, e[size_t(a)] - (w[size_t(a)] - slack_));
  return excess;
}

bool Extractor::on_box_face(CellIndex c) const {
  for (int a = 0; a < 3; ++a) {
    const int q = coord(c, a);
    if (q == r_lo_[size_t(a)] || q == r_hi_[size_t(a)]) return true;
  }
  return false;
}

}  // namespace interlock::detail
