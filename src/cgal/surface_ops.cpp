// surface_ops.cpp — self-intersections, repair, remeshing, point location (CGAL 5.5).
#include "cgal/surface_ops.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <tuple>

#include "interlock/parallel.h"

namespace interlock::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

bool to_surface_mesh(const TriMesh& in, Mesh& out) {
  out.reserve(static_cast<Mesh::size_type>(in.vertices.size()),
              static_cast<Mesh::size_type>(3 * in.triangles.size() / 2),
              static_cast<Mesh::size_type>(in.triangles.size()));
  std::vector<Mesh::Vertex_index> vs;
  vs.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vs.push_back(out.add_vertex(Point(p.x, p.y, p.z)));
  for (const auto& t : in.triangles) {
    auto f = out.add_face(vs[static_cast<size_t>(t[0])], vs[static_cast<size_t>(t[1])],
                          vs[static_cast<size_t>(t[2])]);
    if (f == Mesh::null_face()) return false;
  }
  return true;
}

TriMesh from_surface_mesh(const Mesh& m) {
  // Vertex indices may have gaps (removed elements not yet collected): map them densely.
  TriMesh out;
  std::vector<int32_t> index(m.num_vertices(), -1);  // num_vertices() counts removed slots too
  out.vertices.reserve(m.number_of_vertices());
  for (auto v : m.vertices()) {
    index[v.idx()] = static_cast<int32_t>(out.vertices.size());
    const Point& p = m.point(v);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  out.triangles.reserve(m.number_of_faces());
  for (auto f : m.faces()) {
    std::array<int32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k < 3) t[static_cast<size_t>(k)] = index[v.idx()];
      ++k;
    }
    if (k == 3) out.triangles.push_back(t);
  }
  return out;
}

using FaceKey = std::array<std::tuple<double, double, double>, 3>;

std::vector<FaceKey> face_keys(const TriMesh& m) {
  std::vector<FaceKey> keys;
  keys.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    FaceKey k;
    for (size_t c = 0; c < 3; ++c) {
      const Vec3& p = m.vertices[static_cast<size_t>(t[c])];
      k[c] = {p.x, p.y, p.z};
    }
    std::sort(k.begin(), k.end());
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

Result<SelfIntersections> find_self_intersections(const TriMesh& mesh, size_t split_from) {
  Mesh m;
  if (!to_surface_mesh(mesh, m))
    return make_error(ErrorCode::Internal, "self-intersection check needs a manifold mesh");
  // Two halves side by side on large meshes: split at the median face centre along the
  // longest axis, L the faces whose boxes reach below it, R those reaching above. Two
  // faces can only intersect where their boxes overlap, and an overlap lies below or above
  // the split (or on both sides), so every intersecting pair is within L or within R; a
  // pair found in both is counted once. One core's work was 3.5 s of a 1M-triangle load.
  std::vector<std::vector<Mesh::Face_index>> halves(1);
  if (mesh.triangles.size() >= split_from && !mesh.triangles.empty()) {
    Vec3 low = mesh.vertices[0], high = mesh.vertices[0];  // src/cgal links no core code
    for (const Vec3& p : mesh.vertices)
      for (int a = 0; a < 3; ++a) {
        low[a] = std::min(low[a], p[a]);
        high[a] = std::max(high[a], p[a]);
      }
    const Vec3 size = high - low;
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    std::vector<double> lo(mesh.triangles.size()), hi(mesh.triangles.size()), centre(mesh.triangles.size());
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      lo[f] = std::min({mesh.vertices[size_t(t[0])][axis], mesh.vertices[size_t(t[1])][axis], mesh.vertices[size_t(t[2])][axis]});
      hi[f] = std::max({mesh.vertices[size_t(t[0])][axis], mesh.vertices[size_t(t[1])][axis], mesh.vertices[size_t(t[2])][axis]});
      centre[f] = 0.5 * (lo[f] + hi[f]);
    }
    std::nth_element(centre.begin(), centre.begin() + std::ptrdiff_t(centre.size() / 2), centre.end());
    const double split = centre[centre.size() / 2];
    const double pad = 1e-9 * (std::abs(split) + size[axis]);  // the halves overlap by a margin
    halves.assign(2, {});
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      if (lo[f] <= split + pad) halves[0].push_back(Mesh::Face_index(uint32_t(f)));
      if (hi[f] >= split - pad) halves[1].push_back(Mesh::Face_index(uint32_t(f)));
    }
  } else {
    for (auto f : faces(m)) halves[0].push_back(f);
  }
  std::vector<std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>>> found(halves.size());
  std::vector<std::string> failure(halves.size());
  auto run = [&](size_t k) {
    try {
      PMP::self_intersections(halves[k], m, std::back_inserter(found[k]));
    } catch (const std::exception& e) {
      failure[k] = e.what();
    }
  };
  parallel_for(halves.size(), run);  // side by side (in turn with one worker)
  for (const std::string& f : failure)
    if (!f.empty()) return make_error(ErrorCode::GeometryFailure, "self-intersection check failed: " + f);
  std::vector<std::pair<int32_t, int32_t>> pairs;
  for (const auto& list : found)
    for (const auto& [a, b] : list)
      pairs.emplace_back(int32_t(std::min(a.idx(), b.idx())), int32_t(std::max(a.idx(), b.idx())));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  SelfIntersections out;
  out.pairs = static_cast<int64_t>(pairs.size());
  for (const auto& [a, b] : pairs) {
    out.faces.push_back(a);
    out.faces.push_back(b);
  }
  std::sort(out.faces.begin(), out.faces.end());
  out.faces.erase(std::unique(out.faces.begin(), out.faces.end()), out.faces.end());
  return out;
}

Result<RepairedMesh> repair_self_intersections(const TriMesh& mesh) {
  Mesh m;
  if (!to_surface_mesh(mesh, m))
    return make_error(ErrorCode::Internal, "self-intersection repair needs a manifold mesh");
  bool fixed = false;
  try {
    fixed = PMP::experimental::remove_self_intersections(m, CGAL::parameters::preserve_genus(true));
  } catch (const std::exception& e) {
    return make_error(ErrorCode::InvalidInput, std::string("repair failed: ") + e.what());
  }
  if (!fixed || !CGAL::is_closed(m) || !m.is_valid(false) || PMP::does_self_intersect(m))
    return make_error(ErrorCode::InvalidInput, "repair failed: the patched surface is not a clean closed solid");
  m.collect_garbage();
  RepairedMesh out;
  out.mesh = from_surface_mesh(m);
  // What changed: faces (as position triples) in one mesh and not the other.
  const auto before = face_keys(mesh), after = face_keys(out.mesh);
  std::vector<FaceKey> diff;
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(diff));
  out.faces_removed = static_cast<int64_t>(diff.size());
  diff.clear();
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(diff));
  out.faces_added = static_cast<int64_t>(diff.size());
  return out;
}

struct SurfaceChecker::Impl {
  Mesh mesh;
};

SurfaceChecker::SurfaceChecker(const TriMesh& mesh) : impl_(new Impl) { to_surface_mesh(mesh, impl_->mesh); }
SurfaceChecker::~SurfaceChecker() { delete impl_; }

void SurfaceChecker::set_point(int32_t vertex, Vec3 p) {
  impl_->mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(vertex))) = Point(p.x, p.y, p.z);
}

bool SurfaceChecker::any_intersection(const std::vector<int32_t>& faces) const {
  std::vector<Mesh::Face_index> range;
  range.reserve(faces.size());
  for (int32_t f : faces) range.push_back(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
  return PMP::does_self_intersect(range, impl_->mesh);
}

std::vector<int32_t> SurfaceChecker::intersecting_faces(const std::vector<int32_t>& faces) const {
  std::vector<Mesh::Face_index> range;
  range.reserve(faces.size());
  for (int32_t f : faces) range.push_back(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(range, impl_->mesh, std::back_inserter(pairs));
  std::vector<int32_t> out;
  out.reserve(2 * pairs.size());
  for (const auto& [a, b] : pairs) {
    out.push_back(int32_t(a.idx()));
    out.push_back(int32_t(b.idx()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Result<TriMesh> remove_degenerate_faces(const TriMesh& mesh) {
  Mesh m;
  if (!to_surface_mesh(mesh, m)) return make_error(ErrorCode::Internal, "removing degenerate faces needs a manifold mesh");
  try {
    PMP::remove_degenerate_faces(m);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::GeometryFailure, std::string("removing degenerate faces failed: ") + e.what());
  }
  m.collect_garbage();
  if (!CGAL::is_closed(m)) return make_error(ErrorCode::GeometryFailure, "removing degenerate faces opened the surface");
  return from_surface_mesh(m);
}

bool does_self_intersect(const TriMesh& mesh) {
  Mesh m;
  if (!to_surface_mesh(mesh, m)) return true;
  return PMP::does_self_intersect(m);
}

Result<TriMesh> remesh_isotropic_whole(const TriMesh& mesh, const std::vector<int32_t>& faces, double edge_length,
                                       int iterations) {
  Mesh m;
  if (!to_surface_mesh(mesh, m)) return make_error(ErrorCode::Internal, "remeshing needs a manifold mesh");
  std::vector<Mesh::Face_index> selection;
  if (faces.empty()) {
    for (auto f : m.faces()) selection.push_back(f);
  } else {
    for (int32_t f : faces) selection.push_back(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
  }
  try {
    PMP::isotropic_remeshing(selection, edge_length, m, CGAL::parameters::number_of_iterations(iterations));
  } catch (const std::exception& e) {
    return make_error(ErrorCode::GeometryFailure, std::string("remeshing failed: ") + e.what());
  }
  // Where fine input triangles meet the coarser target (a finely tessellated input), the
  // remesher can leave zero-area faces (seen on a 1M-triangle Buddha head): collapse them.
  bool degenerate = false;
  for (auto f : m.faces()) degenerate = degenerate || PMP::is_degenerate_triangle_face(f, m);
  if (degenerate) {
    PMP::remove_degenerate_faces(m);
    m.collect_garbage();
    for (auto f : m.faces())
      if (PMP::is_degenerate_triangle_face(f, m))
        return make_error(ErrorCode::GeometryFailure, "remeshing left degenerate faces");
  }
  m.collect_garbage();
  if (!CGAL::is_closed(m)) return make_error(ErrorCode::GeometryFailure, "remeshing opened the surface");
  return from_surface_mesh(m);
}


/// Where the selection is a small part of the mesh, the remesher still walks all of it on
/// every iteration (its tangential relaxation computes every vertex's normal; on the
/// deformation's later rounds, a few hundred faces of 10,000-20,000, that was 0.014-0.04 s
/// a call). So it runs on the faces that share a vertex with the selection, a submesh
/// with a border, and the result is put back where the whole mesh's would be.
///
/// That gives the same mesh as remesh_isotropic_whole, element for element: the submesh keeps the
/// order of the mesh's vertices and faces (and so of the edges inside it, each made by the
/// first of its two faces, both in it), every vertex the remesher may move or look around
/// has all its faces in it, and the edges only the submesh has (its border, round faces
/// the remesher never changes) are not the selection's. New elements take the slots the
/// whole mesh would give them: a removed one's, in the same order (Surface_mesh recycles
/// them last removed first), else the next after all the mesh's. The compaction below is
/// Surface_mesh::collect_garbage's (the last element kept fills the first hole), on the
/// whole mesh's index space. A degenerate face anywhere (CGAL's repair then works on the
/// whole mesh) takes remesh_isotropic_whole itself.
Result<TriMesh> remesh_isotropic(const TriMesh& mesh, const std::vector<int32_t>& faces, double edge_length,
                                 int iterations) {
  const size_t nv = mesh.vertices.size(), nf = mesh.triangles.size();
  if (faces.empty()) return remesh_isotropic_whole(mesh, faces, edge_length, iterations);
  std::vector<uint8_t> near(nv, 0), in_sub(nf, 0);
  for (int32_t f : faces)
    for (int32_t v : mesh.triangles[size_t(f)]) near[size_t(v)] = 1;
  size_t sub_faces = 0;
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    in_sub[f] = near[size_t(t[0])] || near[size_t(t[1])] || near[size_t(t[2])];
    sub_faces += in_sub[f];
  }
  if (sub_faces == nf) return remesh_isotropic_whole(mesh, faces, edge_length, iterations);
  auto point = [&](int32_t v) {
    const Vec3& p = mesh.vertices[size_t(v)];
    return Point(p.x, p.y, p.z);
  };
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[f];
    if (!in_sub[f] && CGAL::collinear(point(t[0]), point(t[1]), point(t[2])))
      return remesh_isotropic_whole(mesh, faces, edge_length, iterations);
  }
  // The submesh: its vertices and faces in the mesh's order (`vertex_of`, `face_of`: the
  // mesh's index of each).
  std::vector<int32_t> sub_index(nv, -1), vertex_of, face_of, sub_face(nf, -1);
  for (size_t f = 0; f < nf; ++f)
    if (in_sub[f])
      for (int32_t v : mesh.triangles[f]) sub_index[size_t(v)] = 0;
  Mesh m;
  for (size_t v = 0; v < nv; ++v)
    if (sub_index[v] == 0) {
      sub_index[v] = int32_t(vertex_of.size());
      vertex_of.push_back(int32_t(v));
      m.add_vertex(point(int32_t(v)));
    }
  for (size_t f = 0; f < nf; ++f) {
    if (!in_sub[f]) continue;
    const auto& t = mesh.triangles[f];
    sub_face[f] = int32_t(face_of.size());
    face_of.push_back(int32_t(f));
    if (m.add_face(Mesh::Vertex_index(uint32_t(sub_index[size_t(t[0])])), Mesh::Vertex_index(uint32_t(sub_index[size_t(t[1])])),
                   Mesh::Vertex_index(uint32_t(sub_index[size_t(t[2])]))) == Mesh::null_face())
      return make_error(ErrorCode::Internal, "remeshing needs a manifold mesh");
  }
  auto border_halfedges = [&] {
    size_t n = 0;
    for (auto h : m.halfedges()) n += m.is_border(h);
    return n;
  };
  const size_t border_before = border_halfedges();
  std::vector<Mesh::Face_index> selection;
  selection.reserve(faces.size());
  for (int32_t f : faces) selection.push_back(Mesh::Face_index(uint32_t(sub_face[size_t(f)])));
  try {
    PMP::isotropic_remeshing(selection, edge_length, m, CGAL::parameters::number_of_iterations(iterations));
  } catch (const std::exception& e) {
    return make_error(ErrorCode::GeometryFailure, std::string("remeshing failed: ") + e.what());
  }
  for (auto f : m.faces())
    if (PMP::is_degenerate_triangle_face(f, m)) return remesh_isotropic_whole(mesh, faces, edge_length, iterations);
  if (border_halfedges() != border_before) return make_error(ErrorCode::GeometryFailure, "remeshing opened the surface");
  // The whole mesh's index space: its own elements, then what the remesher appended.
  const size_t sv = vertex_of.size(), sf = face_of.size();
  const size_t total_v = nv + (m.num_vertices() - sv), total_f = nf + (m.num_faces() - sf);
  auto full_vertex = [&](uint32_t i) { return i < sv ? size_t(vertex_of[i]) : nv + (i - sv); };
  auto full_face = [&](uint32_t i) { return i < sf ? size_t(face_of[i]) : nf + (i - sf); };
  std::vector<Vec3> position(total_v);
  std::vector<uint8_t> v_removed(total_v, 0), f_removed(total_f, 0);
  std::vector<std::array<size_t, 3>> corner(total_f);
  for (size_t v = 0; v < nv; ++v) position[v] = mesh.vertices[v];
  for (size_t f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) corner[f][size_t(c)] = size_t(mesh.triangles[f][size_t(c)]);
  for (uint32_t i = 0; i < m.num_vertices(); ++i) {
    const Mesh::Vertex_index v(i);
    const size_t w = full_vertex(i);
    v_removed[w] = m.is_removed(v);
    if (!v_removed[w]) position[w] = {m.point(v).x(), m.point(v).y(), m.point(v).z()};
  }
  for (uint32_t i = 0; i < m.num_faces(); ++i) {
    const Mesh::Face_index f(i);
    const size_t g = full_face(i);
    f_removed[g] = m.is_removed(f);
    if (f_removed[g]) continue;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k < 3) corner[g][size_t(k)] = full_vertex(uint32_t(v.idx()));
      ++k;
    }
    if (k != 3) return make_error(ErrorCode::Internal, "remeshing left a face that is not a triangle");
  }
  // Surface_mesh::collect_garbage's compaction: slot -> the element that ends there.
  auto compact = [](const std::vector<uint8_t>& removed) {
    std::vector<size_t> slot(removed.size());
    for (size_t i = 0; i < slot.size(); ++i) slot[i] = i;
    if (slot.empty()) return slot;
    size_t i0 = 0, i1 = slot.size() - 1;
    for (;;) {
      while (!removed[slot[i0]] && i0 < i1) ++i0;
      while (removed[slot[i1]] && i0 < i1) --i1;
      if (i0 >= i1) break;
      std::swap(slot[i0], slot[i1]);
    }
    slot.resize(removed[slot[i0]] ? i0 : i0 + 1);
    return slot;
  };
  const std::vector<size_t> v_slot = compact(v_removed), f_slot = compact(f_removed);
  std::vector<int32_t> renumber(total_v, -1);
  TriMesh out;
  out.vertices.reserve(v_slot.size());
  for (size_t v : v_slot) {
    renumber[v] = int32_t(out.vertices.size());
    out.vertices.push_back(position[v]);
  }
  out.triangles.reserve(f_slot.size());
  for (size_t f : f_slot)
    out.triangles.push_back({renumber[corner[f][0]], renumber[corner[f][1]], renumber[corner[f][2]]});
  return out;
}

double max_distance_to_surface(const TriMesh& reference, const std::vector<Vec3>& points) {
  if (reference.triangles.empty() || points.empty()) return 0;
  // The tree over the triangles themselves: no halfedge structure to build for a distance
  // (converting the 62,680-face Buddha head cost 0.04 s, a third of the queries' time).
  std::vector<Kernel::Triangle_3> triangles;
  triangles.reserve(reference.triangles.size());
  auto point = [&](int32_t v) {
    const Vec3& p = reference.vertices[static_cast<size_t>(v)];
    return Point(p.x, p.y, p.z);
  };
  for (const auto& t : reference.triangles) triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Tree tree(triangles.cbegin(), triangles.cend());
  // The queries start from the nearest of a few points on the surface (a corner of every
  // 32nd triangle) rather than from one per triangle: the answers are the same closest
  // points, and the search tree of hints costs 0.3 ms instead of 33 (the Buddha head,
  // 4,328 queries, 0.010 -> 0.014 s for them). A hint must lie on the surface: the search
  // takes it as the closest point until it finds a closer one.
  std::vector<Point> hints;
  for (size_t f = 0; f < triangles.size(); f += 32) hints.push_back(triangles[f].vertex(0));
  tree.accelerate_distance_queries(hints.begin(), hints.end());
  double worst = 0;
  for (const Vec3& p : points) worst = std::max(worst, tree.squared_distance(Point(p.x, p.y, p.z)));
  return std::sqrt(worst);
}

std::vector<int8_t> side_of_mesh(const TriMesh& mesh, const std::vector<Vec3>& points) {
  Mesh m;
  std::vector<int8_t> out(points.size(), 0);
  if (!to_surface_mesh(mesh, m)) return out;
  CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(m);
  for (size_t i = 0; i < points.size(); ++i) {
    const CGAL::Bounded_side b = side(Point(points[i].x, points[i].y, points[i].z));
    out[i] = b == CGAL::ON_BOUNDED_SIDE ? 1 : (b == CGAL::ON_BOUNDARY ? 0 : -1);
  }
  return out;
}

}  // namespace interlock::cgal
