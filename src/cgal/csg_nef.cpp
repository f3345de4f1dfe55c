// csg_nef.cpp — model ∩ solid with Nef polyhedra (exact, slow; the `--csg nef` path).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <array>
#include <exception>
#include <string>

#include "cgal/csg.h"

namespace interlock::cgal {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;

bool to_mesh(const TriMesh& in, Mesh& out) {
  std::vector<Mesh::Vertex_index> vs;
  vs.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vs.push_back(out.add_vertex(Point(p.x, p.y, p.z)));
  for (const auto& t : in.triangles)
    if (out.add_face(vs[size_t(t[0])], vs[size_t(t[1])], vs[size_t(t[2])]) == Mesh::null_face()) return false;
  return true;
}

}  // namespace

std::vector<Result<TriMesh>> nef_intersections(const TriMesh& model, const std::vector<const TriMesh*>& solids) {
  std::vector<Result<TriMesh>> results;
  Mesh model_mesh;
  if (!to_mesh(model, model_mesh)) {
    for (size_t i = 0; i < solids.size(); ++i)
      results.push_back(make_error(ErrorCode::Internal, "the model is not a manifold mesh"));
    return results;
  }
  const Nef model_nef(model_mesh);
  for (const TriMesh* solid : solids) {
    try {
      Mesh solid_mesh;
      if (!to_mesh(*solid, solid_mesh)) {
        results.push_back(make_error(ErrorCode::Internal, "a part solid is not a manifold mesh"));
        continue;
      }
      const Nef cut = model_nef * Nef(solid_mesh);
      std::vector<Point> points;
      std::vector<std::vector<std::size_t>> polygons;
      CGAL::convert_nef_polyhedron_to_polygon_soup(cut, points, polygons, true);
      TriMesh out;
      out.vertices.reserve(points.size());
      for (const Point& p : points)
        out.vertices.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
      // A face with holes goes through a constrained triangulation; where its boundary
      // cycles cross (an input that self-intersects: the Nef of it is not a solid) that
      // adds a point the soup has no index for, and the index it reads is never set
      // (Max Planck deformed into a fold, Table 1's grid: a crash in the rounding after).
      // One that lands in range by chance makes a wrong face, which the caller's check of
      // the mesh (closed, manifold, no self-intersection) refuses.
      bool indexed = true;
      for (const auto& poly : polygons)
        for (std::size_t v : poly) indexed = indexed && v < points.size();
      if (!indexed) {
        results.push_back(make_error(ErrorCode::Internal, "Nef's triangulation of a face added a point (crossing boundaries)"));
        continue;
      }
      for (const auto& poly : polygons)
        for (size_t k = 1; k + 1 < poly.size(); ++k)
          out.triangles.push_back({int32_t(poly[0]), int32_t(poly[k]), int32_t(poly[k + 1])});
      results.push_back(std::move(out));
    } catch (const std::exception& e) {
      results.push_back(make_error(ErrorCode::Internal, std::string("Nef intersection failed: ") + e.what()));
    }
  }
  return results;
}

}  // namespace interlock::cgal
