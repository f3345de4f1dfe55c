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
  /// The face neighbour of c across direction d (0..5), or -1 outside the grid.
  CellIndex neighbour(CellIndex c, int d) const {
    int q[3] = {c % dims[0], (c / dims[0]) % dims[1], c / (dims[0] * dims[1])};
    q[d >> 1] += (d & 1) ? -1 : 1;
    if (q[d >> 1] < 0 || q[d >> 1] >= dims[size_t(d >> 1)]) return -1;
    return index(q[0], q[1], q[2]);
  }
};

const char* direction_name(int d);

/// Largest over smallest part (voxel counts); infinity when a part is empty.
double size_ratio(const PartLayout& layout);  ///< "+x", "-x", ...

}  // namespace interlock
