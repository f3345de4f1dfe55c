// split_long_edges.h — longest-edge bisection of a closed triangle mesh: the surface (as a
// point set) stays exactly where it was, only its triangles get smaller.
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/mesh.h"

namespace interlock::detail {

struct SplitStats {
  int64_t splits = 0;     ///< edges split (each adds one vertex and two faces)
  int64_t skipped = 0;    ///< long edges left as they were: not shared by exactly two faces
  bool complete = true;   ///< false: stopped at the safety cap on splits (a bug, or a mesh
                          ///< that is no closed manifold); the mesh is still valid
};

/// Splits, longest first, every edge longer than `max_length` that bounds one of `faces`
/// (or a face made from one of them) at its midpoint, together with both faces on it. The
/// edge split is always the longest of its two faces (Rivara's bisection: no angle falls
/// below half the smallest one before), and no vertex moves, so the surface cannot come to
/// intersect itself. Face indices of the input stay valid for one of each face's pieces;
/// new faces and vertices are appended. Deterministic (ties by vertex indices).
SplitStats split_long_edges(TriMesh& mesh, const std::vector<int32_t>& faces, double max_length);

}  // namespace interlock::detail
