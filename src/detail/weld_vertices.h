// weld_vertices.h — merge vertices at bit-identical positions; drop unreferenced ones.
#pragma once

#include <cstdint>

#include "interlock/mesh.h"

namespace interlock::detail {

struct WeldStats {
  int64_t merged = 0;        ///< vertices removed because another had the same position
  int64_t unreferenced = 0;  ///< vertices no face used, removed
};

/// Welds by exact position when `by_position` is set, and always compacts away vertices no
/// face uses. Deterministic: the survivor of a group is its lowest original index, and
/// survivors keep their original order.
WeldStats weld_vertices(TriMesh& mesh, bool by_position);

}  // namespace interlock::detail
