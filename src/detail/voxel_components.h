// voxel_components.h — connected pieces of the solid lattice points inside one voxel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/grid.h"

namespace interlock::detail {

/// Labels the solid points of an n^3 block (x fastest; n = K+1) by 6-connected component:
/// label[p] = -1 for non-solid points, else 0..count-1 in order of first point. Returns count.
/// Row by row as bit masks (n <= 32; else point by point).
int label_components(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label);

/// The same labels, a breadth-first search point by point: the reference the row-wise
/// labelling is tested against, and its fallback for n > 32.
int label_components_by_points(const std::vector<uint8_t>& solid, int n, std::vector<int32_t>& label);

/// The face-connected component of every `mask` cell over a grid: 0, 1, ... in order of
/// each component's first cell; -1 outside the mask.
std::vector<int32_t> label_regions(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask);

/// The largest face-connected component of `mask` over a grid (ties: the first found).
std::vector<uint8_t> largest_component(const std::array<int, 3>& dims, const std::vector<uint8_t>& mask);

/// Song 2012's accessibility of every `cells` cell: a0 = face neighbours in the set, then
/// three synchronous rounds a_j = a_{j-1} + 0.1^j * (sum of the neighbours' a_{j-1}).
/// Low values mark cells at the tip of something (ALGORITHM.md §2.1). 0 outside the set.
std::vector<float> accessibility(const std::array<int, 3>& dims, const std::vector<uint8_t>& cells);

}  // namespace interlock::detail
