// csg_corefine.cpp — model ∩ solid by corefinement, Epick or Epeck (TOOLCHAIN.md 5.2, 7).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <unordered_map>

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

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using EpickMesh = CGAL::Surface_mesh<Epick::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Epick, CGAL::AABB_face_graph_triangle_primitive<EpickMesh>>>;
using Side = CGAL::Side_of_triangle_mesh<EpickMesh, Epick, CGAL::Default, Tree>;

struct Box {
  double lo[3], hi[3];
};

Box box_of(const TriMesh& mesh, const std::array<int32_t, 3>& t) {
  Box b{};
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = b.hi[a] = mesh.vertices[size_t(t[0])][a];
    for (int k = 1; k < 3; ++k) {
      b.lo[a] = std::min(b.lo[a], mesh.vertices[size_t(t[size_t(k)])][a]);
      b.hi[a] = std::max(b.hi[a], mesh.vertices[size_t(t[size_t(k)])][a]);
    }
  }
  return b;
}

bool meet(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

/// The cells of a coarse grid over the solid's box that may meet the closed solid: those
/// its faces' boxes touch, and those that no path through untouched cells joins to the
/// outside (a cell untouched by the surface is wholly inside or wholly outside). A model
/// face that meets the solid has a point on its surface or inside it, so some cell under
/// the face's box is kept; a superset costs time only. 32 cells along the longest side:
/// several per voxel of a part, so a part's box no longer brings in the model faces in
/// its empty corners.
class SolidCells {
 public:
  SolidCells(const TriMesh& solid, const Box& box) {
    double extent = 0;
    for (int a = 0; a < 3; ++a) extent = std::max(extent, box.hi[a] - box.lo[a]);
    cell_ = extent > 0 ? extent / kCells : 1;
    pad_ = 1e-7 * extent + 1e-12;
    for (int a = 0; a < 3; ++a) {
      origin_[a] = box.lo[a] - cell_;  // one cell of outside on every side
      n_[a] = int(std::ceil((box.hi[a] - box.lo[a]) / cell_)) + 3;
    }
    state_.assign(size_t(n_[0]) * n_[1] * n_[2], kUntouched);
    for (const auto& t : solid.triangles) {
      int lo[3], hi[3];
      range(box_of(solid, t), lo, hi);
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x) state_[index(x, y, z)] = kTouched;
    }
    std::vector<size_t> queue;
    for (int z = 0; z < n_[2]; ++z)
      for (int y = 0; y < n_[1]; ++y)
        for (int x = 0; x < n_[0]; ++x)
          if ((x == 0 || y == 0 || z == 0 || x == n_[0] - 1 || y == n_[1] - 1 || z == n_[2] - 1) &&
              state_[index(x, y, z)] == kUntouched) {
            state_[index(x, y, z)] = kOutside;
            queue.push_back(index(x, y, z));
          }
    const size_t stride[3] = {1, size_t(n_[0]), size_t(n_[0]) * n_[1]};
    for (size_t h = 0; h < queue.size(); ++h) {
      const size_t c = queue[h];
      const int at[3] = {int(c % stride[1]), int((c / stride[1]) % size_t(n_[1])), int(c / stride[2])};
      for (int a = 0; a < 3; ++a)
        for (int s = -1; s <= 1; s += 2) {
          const int q = at[a] + s;
          if (q < 0 || q >= n_[a]) continue;
          const size_t nb = s < 0 ? c - stride[a] : c + stride[a];
          if (state_[nb] != kUntouched) continue;
          state_[nb] = kOutside;
          queue.push_back(nb);
        }
    }
  }
  bool may_meet(const Box& face) const {
    int lo[3], hi[3];
    range(face, lo, hi);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x)
          if (state_[index(x, y, z)] != kOutside) return true;
    return false;
  }

 private:
  static constexpr int kCells = 32;
  static constexpr uint8_t kUntouched = 0, kTouched = 1, kOutside = 2;
  size_t index(int x, int y, int z) const { return (size_t(z) * size_t(n_[1]) + size_t(y)) * size_t(n_[0]) + size_t(x); }
  void range(const Box& b, int lo[3], int hi[3]) const {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(int(std::floor((b.lo[a] - pad_ - origin_[a]) / cell_)), 0, n_[a] - 1);
      hi[a] = std::clamp(int(std::floor((b.hi[a] + pad_ - origin_[a]) / cell_)), 0, n_[a] - 1);
    }
  }
  double cell_ = 1, pad_ = 0;
  double origin_[3] = {0, 0, 0};
  int n_[3] = {1, 1, 1};
  std::vector<uint8_t> state_;
};

/// Where a face of one corefined mesh lies against the other solid, tested at its centroid.
CGAL::Bounded_side side_of_face(const EpickMesh& m, EpickMesh::Face_index f, const Side& other) {
  auto h = m.halfedge(f);
  const auto& p = m.point(m.source(h));
  const auto& q = m.point(m.target(h));
  const auto& r = m.point(m.target(m.next(h)));
  return other(CGAL::centroid(p, q, r));
}

/// The faces of `m` whose connected patch (bounded by the corefinement's intersection
/// edges) lies on `keep` of `other`; false when a patch's test point is on its boundary.
bool select_patches(EpickMesh& m, EpickMesh::Property_map<EpickMesh::Edge_index, bool> constrained, const Side& other,
                    std::vector<EpickMesh::Face_index>& out) {
  auto patch = m.add_property_map<EpickMesh::Face_index, std::size_t>("f:patch", 0).first;
  const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(
      m, patch, CGAL::parameters::edge_is_constrained_map(constrained));
  std::vector<int8_t> inside(n, -1);
  for (auto f : m.faces()) {
    int8_t& in = inside[patch[f]];
    if (in < 0) {
      const CGAL::Bounded_side side = side_of_face(m, f, other);
      if (side == CGAL::ON_BOUNDARY) return false;
      in = side == CGAL::ON_BOUNDED_SIDE;
    }
    if (in) out.push_back(f);
  }
  return true;
}

}  // namespace

struct CorefineModel::Impl {
  const TriMesh* model = nullptr;
  EpickMesh mesh;  // built once; each cut corefines a copy (a copy is an array copy, a build is not)
  bool manifold = false;
  std::vector<Box> boxes;       // per model face
  std::unique_ptr<Side> side;   // point location in the whole model, its tree built once
};

CorefineModel::CorefineModel(const TriMesh& model) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->manifold = to_mesh(model, impl_->mesh);
  if (!impl_->manifold) return;
  impl_->boxes.reserve(model.triangles.size());
  for (const auto& t : model.triangles) impl_->boxes.push_back(box_of(model, t));
  impl_->side = std::make_unique<Side>(impl_->mesh);
  (*impl_->side)(Epick::Point_3(0, 0, 0));  // builds the tree here, not in the first of several threads
}

CorefineModel::~CorefineModel() = default;

/// model ∩ solid from the model's faces near the solid only. A face whose box misses the
/// solid's box (or every cell of it that may meet the solid, SolidCells) is outside the
/// solid and not in the result, so the other faces (an open patch; its border lies
/// outside the solid) are corefined
/// with the solid, and each patch between intersection edges is kept by one point test:
/// the model's patches inside the solid, the solid's patches inside the whole model.
/// CGAL's Boolean does the same on the whole model — boxing and sorting every face and
/// edge of it per cut. Fails (the caller then corefines the whole model) when a test
/// point is on the other surface (coplanar faces) or the patch is not a surface mesh.
Result<TriMesh> CorefineModel::intersect_near(const TriMesh& solid) const {
  const Impl& m = *impl_;
  if (!m.manifold) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  if (solid.vertices.empty()) return make_error(ErrorCode::Internal, "empty solid");
  Box near{};
  for (int a = 0; a < 3; ++a) {
    near.lo[a] = near.hi[a] = solid.vertices[0][a];
    for (const Vec3& p : solid.vertices) {
      near.lo[a] = std::min(near.lo[a], p[a]);
      near.hi[a] = std::max(near.hi[a], p[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {  // a margin far above rounding, far below a voxel
    const double pad = 1e-6 * (near.hi[a] - near.lo[a]) + 1e-9;
    near.lo[a] -= pad;
    near.hi[a] += pad;
  }
  EpickMesh patch, b;
  std::vector<EpickMesh::Vertex_index> index(m.model->vertices.size());
  std::vector<uint8_t> used(m.model->vertices.size(), 0);
  const SolidCells cells(solid, near);
  for (size_t f = 0; f < m.boxes.size(); ++f) {
    if (!meet(m.boxes[f], near) || !cells.may_meet(m.boxes[f])) continue;
    std::array<EpickMesh::Vertex_index, 3> v;
    for (int k = 0; k < 3; ++k) {
      const size_t i = size_t(m.model->triangles[f][size_t(k)]);
      if (!used[i]) {
        used[i] = 1;
        const Vec3& p = m.model->vertices[i];
        index[i] = patch.add_vertex(Epick::Point_3(p.x, p.y, p.z));
      }
      v[size_t(k)] = index[i];
    }
    if (patch.add_face(v[0], v[1], v[2]) == EpickMesh::null_face())
      return make_error(ErrorCode::Internal, "the model's faces near the part are not a surface mesh");
  }
  if (!to_mesh(solid, b)) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  const EpickMesh solid_mesh(b);  // the solid before corefinement, for point location
  const Side in_solid(solid_mesh);
  auto patch_constrained = patch.add_property_map<EpickMesh::Edge_index, bool>("e:constrained", false).first;
  auto b_constrained = b.add_property_map<EpickMesh::Edge_index, bool>("e:constrained", false).first;
  namespace PMP = CGAL::Polygon_mesh_processing;
  try {
    if (!patch.is_empty())
      PMP::corefine(patch, b, PMP::parameters::edge_is_constrained_map(patch_constrained).throw_on_self_intersection(true),
                    PMP::parameters::edge_is_constrained_map(b_constrained));
  } catch (const PMP::Corefinement::Self_intersection_exception&) {
    return make_error(ErrorCode::Internal, "an input self-intersects near the cut");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::Internal, std::string("corefinement failed: ") + e.what());
  }
  std::vector<EpickMesh::Face_index> from_patch, from_solid;
  if (!select_patches(patch, patch_constrained, in_solid, from_patch) ||
      !select_patches(b, b_constrained, *m.side, from_solid))
    return make_error(ErrorCode::Internal, "a patch touches the other surface (coplanar faces)");
  // One mesh from both selections: the intersection curves' vertices are in both meshes
  // at the same coordinates (the corefinement rounds each exact point once), joined here.
  TriMesh out;
  struct Key {
    double x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h[3];
      std::memcpy(&h[0], &k.x, 8);
      std::memcpy(&h[1], &k.y, 8);
      std::memcpy(&h[2], &k.z, 8);
      return size_t((h[0] * 0x9E3779B97F4A7C15ull) ^ (h[1] * 0xC2B2AE3D27D4EB4Full) ^ (h[2] * 0x165667B19E3779F9ull));
    }
  };
  std::unordered_map<Key, int32_t, Hash> at;
  auto add = [&](const EpickMesh& mesh, const std::vector<EpickMesh::Face_index>& faces) {
    for (auto f : faces) {
      std::array<int32_t, 3> t{};
      int k = 0;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
        const auto& p = mesh.point(v);
        const Key key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // +0.0: -0 and 0 are one point
        auto [it, inserted] = at.emplace(key, int32_t(out.vertices.size()));
        if (inserted) out.vertices.push_back({key.x, key.y, key.z});
        if (k < 3) t[size_t(k)] = it->second;
        ++k;
      }
      if (k != 3) return false;
      out.triangles.push_back(t);
    }
    return true;
  };
  if (!add(patch, from_patch) || !add(b, from_solid))
    return make_error(ErrorCode::Internal, "the corefinement left a face that is not a triangle");
  return out;
}

Result<TriMesh> CorefineModel::intersect(const TriMesh& solid, bool exact) const {
  if (exact) return intersect_model<CGAL::Exact_predicates_exact_constructions_kernel>(*impl_->model, solid);
  if (!impl_->manifold) return make_error(ErrorCode::Internal, "an input of the intersection is not a manifold mesh");
  EpickMesh a(impl_->mesh);
  return intersect_mesh(a, solid);
}

}  // namespace interlock::cgal
