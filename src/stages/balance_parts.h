// balance_parts.h — local search on a verified layout: move single voxels between parts
// while the exact verifier still passes (private to src/stages).
#pragma once

#include <cstdint>

#include "interlock/parts.h"
#include "interlock/random.h"
#include "interlock/verify_interlocking.h"
#include "stages/move_check.h"

namespace interlock::detail {

struct BalanceStats {
  int moves = 0;       // accepted voxel moves
  int64_t trials = 0;  // moves tried (MoveCheck, then the verifier)
  double ratio_before = 0, ratio_after = 0;  // largest / smallest part
};

/// Moves boundary voxels from parts larger than mean * (1 + tolerance) to smaller
/// neighbouring parts, and into parts smaller than mean * (1 - tolerance), accepting a move
/// only when `verify_interlocking` passes on the result (a move that disconnects a part or
/// blocks a removal through the moved voxel is rejected without the full verifier: it
/// would fail it). The layout must verify on entry and verifies on return. At most
/// `max_trials` moves tried.
BalanceStats balance_parts(PartLayout& layout, const VerifyOptions& verify, double tolerance, Rng& rng,
                           int64_t max_trials);


}  // namespace interlock::detail
