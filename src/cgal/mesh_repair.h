// mesh_repair.h — CGAL-free interface to the CGAL routines that check and repair inputs.
// Only src/cgal/*.cpp include CGAL; callers see interlock types only.
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::cgal {

struct SelfIntersections {
  int64_t pairs = 0;           ///< intersecting face pairs (CGAL's self_intersections count)
  std::vector<int32_t> faces;  ///< the distinct faces involved, sorted
};

/// Face pairs that intersect other than along a shared edge or vertex. Precondition: the
/// mesh is an edge-manifold polygon mesh with consistent orientation (it may be open).
Result<SelfIntersections> find_self_intersections(const TriMesh& mesh);

struct RepairedMesh {
  TriMesh mesh;
  int64_t faces_removed = 0;  ///< faces of the input that are gone
  int64_t faces_added = 0;    ///< faces of the result that are new
};

/// CGAL's remove_self_intersections: removes the offending faces and their neighbourhood,
/// refills the holes, smooths the patch. Succeeds only when the result is closed, manifold
/// and free of self-intersections; otherwise ErrorCode::InvalidInput.
Result<RepairedMesh> repair_self_intersections(const TriMesh& mesh);

}  // namespace interlock::cgal
