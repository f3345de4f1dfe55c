// part_count_bound.h — a proof that a build volume needs at least K parts: K cells whose
// material no single part could hold two of.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/grid.h"
#include "interlock/material_boxes.h"

namespace interlock {

/// Cells with material that lie pairwise too far apart to share a part: the union of any
/// two of their boxes (`material`, per cell, as the verifier measures parts) does not fit
/// `build_volume_mm` in any orientation (fits_build_volume). Every cell with material ends
/// in some part, so a layout needs at least as many parts as there are cells here. Found
/// greedily (the largest of 26 sweeps, cells taken farthest first along each axis, face and
/// body diagonal), so it is a lower bound, not the least count; at most `at_most` + 1 cells
/// (one more than that shows the count over `at_most`). Only cells with a face neighbour
/// without material are candidates: the extreme ones are among them. Empty without a
/// build volume.
std::vector<CellIndex> cells_pairwise_apart(const std::array<int, 3>& dims, const std::vector<MaterialBox>& material,
                                            const std::array<double, 3>& build_volume_mm, int at_most);

}  // namespace interlock
