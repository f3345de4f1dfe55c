// cut_parts.cpp — CSG of every part with the model, with fallbacks and checks.
#include "interlock/cut_parts.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cgal/csg.h"
#include "cgal/surface_ops.h"
#include "detail/mesh_topology.h"
#include "interlock/parallel.h"

namespace interlock {

const char* csg_method_name(CsgMethod m) {
  switch (m) {
    case CsgMethod::Auto: return "auto";
    case CsgMethod::Epick: return "epick";
    case CsgMethod::Epeck: return "epeck";
    case CsgMethod::Nef: return "nef";
  }
  return "?";
}

bool parse_csg_method(const std::string& name, CsgMethod& out) {
  for (CsgMethod m : {CsgMethod::Auto, CsgMethod::Epick, CsgMethod::Epeck, CsgMethod::Nef})
    if (name == csg_method_name(m)) {
      out = m;
      return true;
    }
  return false;
}

namespace {

// Through memory on purpose: GCC 12 at -O3 vectorised float(x), float(y) of a vertex here
// and then stored the original doubles as if double(float(v)) were v, so the x and y of
// every "rounded" vertex kept full precision (the check passed meshes whose STL files
// self-intersect). The volatile store forces the real rounding.
double to_float32(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

}  // namespace

TriMesh round_to_float(const TriMesh& mesh, CoordinateRounding round) {
  TriMesh out;
  std::map<std::array<float, 3>, int32_t> index;
  std::vector<int32_t> remap(mesh.vertices.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    const Vec3 q = round ? Vec3{round(p.x), round(p.y), round(p.z)} : Vec3{to_float32(p.x), to_float32(p.y), to_float32(p.z)};
    const std::array<float, 3> key{float(q.x), float(q.y), float(q.z)};
    auto [it, inserted] = index.emplace(key, int32_t(out.vertices.size()));
    if (inserted) out.vertices.push_back(q);
    remap[v] = it->second;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int32_t, 3> r{remap[size_t(t[0])], remap[size_t(t[1])], remap[size_t(t[2])]};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) out.triangles.push_back(r);
  }
  return out;
}

std::string part_mesh_defect(const TriMesh& mesh) {
  if (mesh.triangles.empty()) return "empty (the part does not meet the model)";
  const detail::Topology t = detail::analyze_topology(mesh);
  if (t.degenerate_faces) return std::to_string(t.degenerate_faces) + " degenerate faces";
  if (t.boundary_edges) return "not closed (" + std::to_string(t.boundary_edges) + " boundary edges)";
  if (t.nonmanifold_edges || t.nonmanifold_vertices)
    return "not 2-manifold (" + std::to_string(t.nonmanifold_edges) + " edges, " +
           std::to_string(t.nonmanifold_vertices) + " vertices)";
  if (t.inconsistent_edges) return "inconsistently oriented";
  if (t.components != 1) return std::to_string(t.components) + " components";
  if (!(signed_volume(mesh) > 0)) return "non-positive volume";
  if (cgal::does_self_intersect(mesh)) return "self-intersecting";
  return {};
}

namespace {

struct Checked {
  TriMesh mesh;
  int repairs = 0;  ///< float-rounding folds repaired
  int slivers = 0;
  double sliver_volume = 0;
};

/// Drops the components other than the largest when each is below `sliver_mm3`.
void drop_slivers(Checked& c, double sliver_mm3) {
  const detail::Topology t = detail::analyze_topology(c.mesh);
  if (t.components <= 1 || !t.is_closed_manifold_oriented()) return;
  std::vector<double> volume(size_t(t.components), 0);
  for (size_t f = 0; f < c.mesh.triangles.size(); ++f) {
    const auto& tri = c.mesh.triangles[f];
    const Vec3 a = c.mesh.vertices[size_t(tri[0])], b = c.mesh.vertices[size_t(tri[1])], d = c.mesh.vertices[size_t(tri[2])];
    volume[size_t(t.face_component[f])] +=
        (a.x * (b.y * d.z - b.z * d.y) - a.y * (b.x * d.z - b.z * d.x) + a.z * (b.x * d.y - b.y * d.x)) / 6.0;
  }
  const size_t keep = size_t(std::max_element(volume.begin(), volume.end()) - volume.begin());
  for (size_t k = 0; k < volume.size(); ++k)
    if (k != keep && !(std::abs(volume[k]) < sliver_mm3)) return;  // a real second piece
  TriMesh kept;
  std::vector<int32_t> index(c.mesh.vertices.size(), -1);
  for (size_t f = 0; f < c.mesh.triangles.size(); ++f) {
    if (size_t(t.face_component[f]) != keep) continue;
    std::array<int32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      int32_t& v = index[size_t(c.mesh.triangles[f][size_t(k)])];
      if (v < 0) {
        v = int32_t(kept.vertices.size());
        kept.vertices.push_back(c.mesh.vertices[size_t(c.mesh.triangles[f][size_t(k)])]);
      }
      tri[size_t(k)] = v;
    }
    kept.triangles.push_back(tri);
  }
  for (size_t k = 0; k < volume.size(); ++k)
    if (k != keep) c.sliver_volume += std::abs(volume[k]);
  c.slivers += int(volume.size()) - 1;
  c.mesh = std::move(kept);
}

/// The checked, float-rounded result of one method; the defect as the error otherwise.
/// `in_pieces`: the result is a clean solid in more than one piece (closed, manifold,
/// oriented, no degenerate face): the model's shape inside the part, not the arithmetic.
Result<Checked> checked(Result<TriMesh> cut, double sliver_mm3, bool* in_pieces = nullptr) {
  if (!cut) return cut.error();
  for (const auto& t : cut.value().triangles)  // no kernel's result is read out of bounds
    for (int32_t v : t)
      if (v < 0 || size_t(v) >= cut.value().vertices.size())
        return make_error(ErrorCode::Internal, "a face names a vertex the result does not have");
  Checked c;
  c.mesh = round_to_float(cut.value());
  if (sliver_mm3 > 0) drop_slivers(c, sliver_mm3);
  const std::string defect = settle_rounded_mesh(c.mesh, c.repairs);
  if (!defect.empty()) {
    if (in_pieces) {
      const detail::Topology t = detail::analyze_topology(c.mesh);
      *in_pieces = t.components > 1 && t.is_closed_manifold_oriented() && t.degenerate_faces == 0;
    }
    return make_error(ErrorCode::Internal, defect);
  }
  return c;
}

}  // namespace

std::string settle_rounded_mesh(TriMesh& mesh, int& repairs, CoordinateRounding round) {
  std::string defect = part_mesh_defect(mesh);
  // Rounding to float32 can fold a needle triangle of the cut (edges of a micrometre, its
  // apex almost on the opposite edge) over its neighbour. CGAL's local repair removes the
  // fold and refills the patch (a few faces, well below a tenth of a millimetre); the
  // result is rounded and checked again.
  // Or it puts the apex exactly on the opposite edge: a flat triangle, which CGAL's
  // remove_degenerate_faces flips or collapses away (no new point, so the rounding after it
  // moves nothing). On Table 1's Buddha head it hit one or two parts on 3 of seeds 1-24,
  // each part then cut with Nef (3.4-4.7 s of CSG instead of about 0.7).
  for (int pass = 0; pass < 3; ++pass) {
    Result<TriMesh> repaired = make_error(ErrorCode::Internal, "no repair");
    if (defect == "self-intersecting") {
      auto r = cgal::repair_self_intersections(mesh);
      if (r) repaired = std::move(r.value().mesh);
    } else if (defect.find("degenerate faces") != std::string::npos) {
      repaired = cgal::remove_degenerate_faces(mesh);
    }
    if (!repaired) break;
    mesh = round_to_float(repaired.value(), round);
    ++repairs;
    defect = part_mesh_defect(mesh);
  }
  if (defect.empty()) renumber_by_first_use(mesh);
  return defect;
}

Result<CutReport> cut_parts(const TriMesh& model, const std::vector<PartSolid>& solids, CsgMethod method,
                            double sliver_mm3) {
  const size_t n = solids.size();
  std::vector<Result<Checked>> results(n, make_error(ErrorCode::Internal, "not cut"));
  std::vector<std::string> methods(n), failures(n);
  // A clean cut in pieces is the model's shape inside the part (a thin neck leaving its
  // voxels and coming back), which exact arithmetic cannot join: the slower kernels are
  // not tried on it (the parts are made again instead). On the 1M-triangle Buddha head,
  // seed 1, whose parts came out in pieces three times, the failure took 515 s with them
  // and 275 s without.
  std::vector<uint8_t> in_pieces(n, 0);
  if (method != CsgMethod::Nef) {
    const cgal::CorefineModel prepared(model);
    parallel_for(n, [&](size_t i) {
      // Auto and Epick: the model's faces near the part first (the same Boolean at the cost
      // of the part's neighbourhood, not of the whole model), then the whole model.
      enum class Try { Near, Epick, Epeck };
      std::vector<Try> tries;
      if (method == CsgMethod::Epeck) tries = {Try::Epeck};
      else if (method == CsgMethod::Epick) tries = {Try::Near, Try::Epick};
      else tries = {Try::Near, Try::Epick, Try::Epeck};
      for (Try t : tries) {
        bool pieces = false;
        results[i] = checked(t == Try::Near ? prepared.intersect_near(solids[i].mesh)
                                            : prepared.intersect(solids[i].mesh, t == Try::Epeck),
                             sliver_mm3, &pieces);
        const char* name = t == Try::Near ? "epick-near" : t == Try::Epick ? "epick" : "epeck";
        if (results[i]) {
          methods[i] = name;
          break;
        }
        failures[i] += std::string(failures[i].empty() ? "" : "; ") + name + ": " + results[i].error().message;
        if (pieces) {  // the near faces' Boolean is the same solid: the whole model's would be too
          in_pieces[i] = 1;
          failures[i] += ", a clean cut in pieces: no other kernel tried";
          break;
        }
      }
    });
  }
  // Nef for everything still without a clean result (sequential: one exact model Nef).
  std::vector<const TriMesh*> left;
  std::vector<size_t> left_index;
  if (method == CsgMethod::Auto || method == CsgMethod::Nef)
    for (size_t i = 0; i < n; ++i)
      if (!results[i] && !in_pieces[i]) {
        left.push_back(&solids[i].mesh);
        left_index.push_back(i);
      }
  if (!left.empty()) {
    std::vector<Result<TriMesh>> nef = cgal::nef_intersections(model, left);
    for (size_t j = 0; j < left.size(); ++j) {
      const size_t i = left_index[j];
      results[i] = checked(std::move(nef[j]), sliver_mm3);
      if (results[i]) methods[i] = "nef";
      else failures[i] += std::string(failures[i].empty() ? "" : "; ") + "nef: " + results[i].error().message;
    }
  }
  CutReport report;
  report.model_volume_mm3 = signed_volume(model);
  for (size_t i = 0; i < n; ++i) {
    if (!results[i])
      return make_error(ErrorCode::GeometryFailure, "part " + std::to_string(i + 1) + ": no clean CSG result (" + failures[i] + ")");
    CutPart part;
    report.slivers += results[i].value().slivers;
    report.rounding_repairs += results[i].value().repairs;
    report.sliver_volume_mm3 += results[i].value().sliver_volume;
    part.mesh = std::move(results[i].value().mesh);
    part.volume_mm3 = signed_volume(part.mesh);
    part.bbox = bounding_box(part.mesh.vertices);
    part.method = methods[i];
    report.parts_volume_mm3 += part.volume_mm3;
    report.fallbacks += !failures[i].empty() && methods[i] != "epick-near" && methods[i] != "epick";
    report.parts.push_back(std::move(part));
  }
  return report;
}

}  // namespace interlock
