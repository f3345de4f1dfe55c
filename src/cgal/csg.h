// csg.h — CGAL-free interface to the Boolean intersection of closed solids (CGAL 5.5):
// corefinement with either kernel (csg_corefine.cpp) and Nef polyhedra (csg_nef.cpp).
// Callers see interlock types only; the results are not checked here (the cut stage does).
#pragma once

#include <memory>
#include <vector>

#include "interlock/mesh.h"
#include "interlock/result.h"

namespace interlock::cgal {

/// The model prepared for many cuts by PMP::corefine_and_compute_intersection with
/// throw_on_self_intersection: its Epick mesh is built once and each cut corefines a copy
/// of it (building a surface mesh face by face costs more than copying one). `model` must
/// outlive this; intersect() may be called from several threads at once.
class CorefineModel {
 public:
  explicit CorefineModel(const TriMesh& model);
  ~CorefineModel();
  CorefineModel(const CorefineModel&) = delete;
  CorefineModel& operator=(const CorefineModel&) = delete;
  /// model ∩ solid; `exact` selects Epeck (the model's mesh built for the call, results
  /// rounded to double) instead of Epick. Fails with ErrorCode::Internal naming the reason:
  /// an input self-intersects near the cut, or the result would not be a 2-manifold (CGAL
  /// 5.5 returns false then).
  Result<TriMesh> intersect(const TriMesh& solid, bool exact) const;
  /// model ∩ solid (Epick) from the model's faces whose boxes meet the solid's box: those
  /// faces corefined with the solid, each patch between the intersection curves kept or
  /// dropped by one point test (Side_of_triangle_mesh; the whole model's tree built once).
  /// Fails when a test point lies on the other surface (coplanar faces) or the faces near
  /// the solid are not a surface mesh; intersect() is the fallback.
  Result<TriMesh> intersect_near(const TriMesh& solid) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// model ∩ solid for every solid with Nef_polyhedron_3<Epeck> (the model's Nef built once),
/// triangulated and rounded to double. One result per solid, in order.
std::vector<Result<TriMesh>> nef_intersections(const TriMesh& model, const std::vector<const TriMesh*>& solids);

}  // namespace interlock::cgal
