// voxel_components.h — connected pieces of the solid lattice points inside one voxel.
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/grid.h"

namespace interlock::detail {

/// Labels the solid points of an n^3 block (x fastest; n = K+1) by 6-connected component:
/// label[p] = -1 for non-solid points, else 0..count-1 in order of first point. Returns count.
int label_components(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label);

}  // namespace interlock::detail
