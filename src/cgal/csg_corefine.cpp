// csg_corefine.cpp — model ∩ solid by corefinement, Epick or Epeck (TOOLCHAIN.md 5.2, 7).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <exception>
#include <memory>
#include <string>

#include "cgal/csg.h"

namespace interlock::cgal {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

template <class Mesh>
bool to_mesh(const TriMesh& in, Mesh& out) {
  using Point = typename Mesh::Point;
  std::vector<typename Mesh::Vertex_index> vs;
  vs.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vs.push_back(out.add_vertex(Point(p.x, p.y, p.z)));
  for (const auto& t : in.triangles)
    if (out.add_face(vs[size_t(t[0])], vs[size_t(t[1])], vs[size_t(t[2])]) == Mesh::null_face()) return false;
  return true;
}

template <class Mesh>
TriMesh from_mesh(const Mesh& m) {
  TriMesh out;
  std::vector<int32_t> index(m.num_vertices(), -1);
  for (auto v : m.vertices()) {
    index[v.idx()] = int32_t(out.vertices.size());
    const auto& p = m.point(v);
    out.vertices.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  for (auto f : m.faces()) {
    std::array<int32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k < 3) t[size_t(k)] = index[v.idx()];
      ++k;
    }
    if (k == 3) out.triangles.push_back(t);
  }
  return out;
}

/// a ∩ solid, where `a` is the model's mesh (corefinement changes it: a copy per cut).
template <class Mesh>
Result<TriMesh> intersect_mesh(Mesh& a, const TriMesh& solid) {
  Mesh b, out;
  if (!to_mesh(solid, b)) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  try {
    if (!PMP::corefine_and_compute_intersection(a, b, out, PMP::parameters::throw_on_self_intersection(true)))
      return make_error(ErrorCode::Internal, "the intersection would not be a 2-manifold");
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    return make_error(ErrorCode::Internal, "an input self-intersects near the cut");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::Internal, std::string("corefinement failed: ") + e.what());
  }
  return from_mesh(out);
}

template <class Kernel>
Result<TriMesh> intersect_model(const TriMesh& model, const TriMesh& solid) {
  CGAL::Surface_mesh<typename Kernel::Point_3> a;
  if (!to_mesh(model, a)) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  return intersect_mesh(a, solid);
}

using EpickMesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

}  // namespace

struct CorefineModel::Impl {
  const TriMesh* model = nullptr;
  EpickMesh mesh;  // built once; each cut corefines a copy (a copy is an array copy, a build is not)
  bool manifold = false;
};

CorefineModel::CorefineModel(const TriMesh& model) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->manifold = to_mesh(model, impl_->mesh);
}

CorefineModel::~CorefineModel() = default;

Result<TriMesh> CorefineModel::intersect(const TriMesh& solid, bool exact) const {
  if (exact) return intersect_model<CGAL::Exact_predicates_exact_constructions_kernel>(*impl_->model, solid);
  if (!impl_->manifold) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  EpickMesh a(impl_->mesh);
  return intersect_mesh(a, solid);
}

}  // namespace interlock::cgal
