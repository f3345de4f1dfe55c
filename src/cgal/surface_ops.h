// surface_ops.h — CGAL-free interface to the CGAL routines on closed surfaces: checking and
// repairing inputs, remeshing, and an exact inside/outside oracle for tests.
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
/// From `split_from` faces on, two halves of the mesh are checked side by side (the same
/// pairs; the default is where the second thread pays for itself: `--check`, best of 11,
/// the bunny's 30k faces 0.108 s whole against 0.084 s in halves; at 6-10k faces, Duck and
/// Max Planck, either way within the noise).
Result<SelfIntersections> find_self_intersections(const TriMesh& mesh, size_t split_from = 20000);

struct RepairedMesh {
  TriMesh mesh;
  int64_t faces_removed = 0;  ///< faces of the input that are gone
  int64_t faces_added = 0;    ///< faces of the result that are new
};

/// CGAL's remove_self_intersections: removes the offending faces and their neighbourhood,
/// refills the holes, smooths the patch. Succeeds only when the result is closed, manifold
/// and free of self-intersections; otherwise ErrorCode::InvalidInput.
Result<RepairedMesh> repair_self_intersections(const TriMesh& mesh);

/// A CGAL copy of a mesh kept alive while its vertices move, for repeated local
/// self-intersection checks without rebuilding (vertex and face indices match the TriMesh).
class SurfaceChecker {
 public:
  explicit SurfaceChecker(const TriMesh& mesh);
  ~SurfaceChecker();
  SurfaceChecker(const SurfaceChecker&) = delete;
  SurfaceChecker& operator=(const SurfaceChecker&) = delete;
  void set_point(int32_t vertex, Vec3 p);
  /// Whether any two of the listed faces intersect (other than along shared edges/vertices).
  bool any_intersection(const std::vector<int32_t>& faces) const;
  /// The listed faces that intersect another listed face, sorted and distinct.
  std::vector<int32_t> intersecting_faces(const std::vector<int32_t>& faces) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// CGAL's remove_degenerate_faces (edge collapses and flips of the zero-area faces); the
/// result must still be closed, else ErrorCode::GeometryFailure.
Result<TriMesh> remove_degenerate_faces(const TriMesh& mesh);

/// Whether the mesh has any self-intersecting face pair (precondition as above).
bool does_self_intersect(const TriMesh& mesh);

/// CGAL's isotropic remeshing of the faces listed (all when empty) towards `edge_length`,
/// `iterations` rounds. The mesh stays closed and manifold. Returns the remeshed mesh.
/// CGAL works on the faces sharing a vertex with those listed only (its passes otherwise
/// walk the whole mesh); the result is remesh_isotropic_whole's, element for element.
Result<TriMesh> remesh_isotropic(const TriMesh& mesh, const std::vector<int32_t>& faces, double edge_length,
                                 int iterations);
/// The same on CGAL's copy of the whole mesh: the reference remesh_isotropic reproduces
/// (and what it falls back to when a face is degenerate).
Result<TriMesh> remesh_isotropic_whole(const TriMesh& mesh, const std::vector<int32_t>& faces, double edge_length,
                                       int iterations);

/// The largest distance from any of `points` to the surface of `reference` (AABB tree).
double max_distance_to_surface(const TriMesh& reference, const std::vector<Vec3>& points);

/// Side_of_triangle_mesh for every point: +1 inside, 0 on the boundary, -1 outside.
/// Exact predicates; used as the test oracle of the ray-parity sampler.
std::vector<int8_t> side_of_mesh(const TriMesh& mesh, const std::vector<Vec3>& points);

}  // namespace interlock::cgal
