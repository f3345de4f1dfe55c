// move_check.h — one voxel's move between parts, checked in the cells around it before the
// exact verifier is asked (private to src/stages).
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/parts.h"

namespace interlock::detail {

/// A voxel move's check in the cells around it, before the whole verifier: `breaks` says
/// whether moving cell c from part `from` (`from_size` cells before the move) to part `to`
/// (which holds other cells), the label already changed, disconnects `from`, leaves c apart
/// from `to`, or blocks a straight-line removal through c (a later part ahead of c along
/// `to`'s direction, or c ahead of an earlier part's cell along that part's, or `to`
/// without a direction). Each is a failure verify_interlocking
/// reports too ("connected", "disassembly"), so true means the verifier fails; false says
/// nothing, and none of it assumes the layout verified before the move. Most moves that
/// balance_parts and gather_base try fail so (balance_parts on Table 1's rabbit, seed 1:
/// 1,809 of the 2,495 moves tried, each failing the verifier too).
class MoveCheck {
 public:
  bool breaks(const PartLayout& layout, CellIndex c, PartId from, PartId to, int64_t from_size);

 private:
  std::vector<uint32_t> stamp_;
  uint32_t stamp_value_ = 0;
  std::vector<CellIndex> queue_;
};

}  // namespace interlock::detail
