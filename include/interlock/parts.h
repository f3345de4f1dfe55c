// parts.h — a voxel part layout: which part every cell belongs to, in disassembly order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/grid.h"

namespace interlock {

using PartId = int16_t;  ///< 0 = no part; k = the part removed k-th (1 = the key)

struct PartLayout {
  std::array<int, 3> dims{0, 0, 0};   ///< cells along x, y, z (x fastest)
  std::vector<PartId> labels;         ///< per cell
  std::vector<uint8_t> solid;         ///< per cell: 1 = internal (blocking counts), 0 = boundary
  std::vector<int8_t> directions;     ///< per part (index k-1): removal direction 0..5 (+x,-x,+y,-y,+z,-z); the last part: -1
  int part_count = 0;

  int64_t cell_count() const { return int64_t(dims[0]) * dims[1] * dims[2]; }
  CellIndex index(int x, int y, int z) const { return (z * dims[1] + y) * dims[0] + x; }
};

const char* direction_name(int d);

/// Largest over smallest part (voxel counts); infinity when a part is empty.
double size_ratio(const PartLayout& layout);  ///< "+x", "-x", ...

}  // namespace interlock
