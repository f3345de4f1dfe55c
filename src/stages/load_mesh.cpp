// load_mesh.cpp — read, convert to mm, weld, validate, fix orientation, repair small folds.
#include "interlock/load_mesh.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "cgal/surface_ops.h"
#include "detail/mesh_topology.h"
#include "detail/weld_vertices.h"
#include "io/read_mesh_file.h"

namespace interlock {

double millimetres_per(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimetre: return 1.0;
    case LengthUnit::Centimetre: return 10.0;
    case LengthUnit::Metre: return 1000.0;
    case LengthUnit::Inch: return 25.4;
  }
  return 1.0;
}

const char* unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimetre: return "mm";
    case LengthUnit::Centimetre: return "cm";
    case LengthUnit::Metre: return "m";
    case LengthUnit::Inch: return "in";
  }
  return "mm";
}

std::optional<LengthUnit> parse_unit(const std::string& text) {
  if (text == "mm") return LengthUnit::Millimetre;
  if (text == "cm") return LengthUnit::Centimetre;
  if (text == "m") return LengthUnit::Metre;
  if (text == "in") return LengthUnit::Inch;
  return std::nullopt;
}

namespace {

std::string plural(int64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee 1983).
double solid_angle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 x = a - p, y = b - p, z = c - p;
  const double lx = norm(x), ly = norm(y), lz = norm(z);
  const double num = dot(x, cross(y, z));
  const double den = lx * ly * lz + dot(x, y) * lz + dot(y, z) * lx + dot(z, x) * ly;
  return 2.0 * std::atan2(num, den);
}

/// Turns every outermost-inverted component outward: a component's volume must be positive
/// at even nesting depth and negative (a cavity) at odd depth. Returns how many flipped.
std::vector<double> component_volumes(const TriMesh& mesh, const detail::Topology& topo) {
  std::vector<double> volume(static_cast<size_t>(topo.components), 0.0);
  const Vec3 o = mesh.vertices.front();
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    volume[static_cast<size_t>(topo.face_component[f])] +=
        dot(mesh.vertices[static_cast<size_t>(t[0])] - o,
            cross(mesh.vertices[static_cast<size_t>(t[1])] - o, mesh.vertices[static_cast<size_t>(t[2])] - o)) /
        6.0;
  }
  return volume;
}

/// The components of an oriented mesh that enclose material (a positive volume), largest
/// first; cavities (negative) are left out.
std::vector<MeshReport::Solid> list_solids(const TriMesh& mesh, const detail::Topology& topo) {
  const std::vector<double> volume = component_volumes(mesh, topo);
  std::vector<MeshReport::Solid> solid(volume.size());
  std::vector<bool> seen(volume.size(), false);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto c = static_cast<size_t>(topo.face_component[f]);
    for (int32_t v : mesh.triangles[f]) {
      const Vec3 p = mesh.vertices[static_cast<size_t>(v)];
      Box3& b = solid[c].bbox_mm;
      if (!seen[c]) b.min = b.max = p;
      seen[c] = true;
      b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
      b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
    }
  }
  std::vector<MeshReport::Solid> out;
  for (size_t c = 0; c < volume.size(); ++c)
    if (volume[c] > 0) {
      solid[c].volume_mm3 = volume[c];
      out.push_back(solid[c]);
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const MeshReport::Solid& a, const MeshReport::Solid& b) { return a.volume_mm3 > b.volume_mm3; });
  return out;
}

int64_t orient_components(TriMesh& mesh, const detail::Topology& topo) {
  const auto nc = static_cast<size_t>(topo.components);
  const std::vector<double> volume = component_volumes(mesh, topo);
  std::vector<int32_t> sample_vertex(nc, -1);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto c = static_cast<size_t>(topo.face_component[f]);
    if (sample_vertex[c] < 0) sample_vertex[c] = mesh.triangles[f][0];
  }
  std::vector<bool> flip(nc, false);
  constexpr size_t kMaxNestingTest = 64;  // beyond this, trust the global sign only
  if (nc == 1 || nc > kMaxNestingTest) {
    double total = 0;
    for (double v : volume) total += v;
    if (total < 0) std::fill(flip.begin(), flip.end(), true);
  } else {
    for (size_t c = 0; c < nc; ++c) {
      const Vec3 p = mesh.vertices[static_cast<size_t>(sample_vertex[c])];
      std::vector<double> winding(nc, 0.0);
      for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto j = static_cast<size_t>(topo.face_component[f]);
        if (j == c) continue;
        const auto& t = mesh.triangles[f];
        winding[j] += solid_angle(p, mesh.vertices[static_cast<size_t>(t[0])],
                                  mesh.vertices[static_cast<size_t>(t[1])],
                                  mesh.vertices[static_cast<size_t>(t[2])]);
      }
      int depth = 0;
      for (size_t j = 0; j < nc; ++j)
        if (std::abs(winding[j]) > 2 * std::numbers::pi) ++depth;  // |w| > 1/2
      const bool want_positive = depth % 2 == 0;
      flip[c] = (volume[c] > 0) != want_positive;
    }
  }
  int64_t flipped = 0;
  for (size_t c = 0; c < nc; ++c) flipped += flip[c] ? 1 : 0;
  if (flipped == 0) return 0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    if (flip[static_cast<size_t>(topo.face_component[f])]) std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
  return flipped;
}

std::vector<std::string> describe(const MeshDefects& d) {
  std::vector<std::string> out;
  if (d.nonfinite_vertices) out.push_back("non-finite coordinates: " + plural(d.nonfinite_vertices, "vertex", "vertices"));
  if (d.bad_indices) out.push_back("out-of-range or negative face indices: " + std::to_string(d.bad_indices));
  if (d.short_polygons) out.push_back("faces with fewer than 3 corners: " + std::to_string(d.short_polygons));
  if (d.degenerate_faces) out.push_back("degenerate faces: " + std::to_string(d.degenerate_faces));
  if (d.boundary_edges)
    out.push_back("open boundary: " + plural(d.holes, "hole", "holes") + ", " +
                  plural(d.boundary_edges, "boundary edge", "boundary edges"));
  if (d.nonmanifold_edges) out.push_back("non-manifold edges: " + std::to_string(d.nonmanifold_edges));
  if (d.nonmanifold_vertices) out.push_back("non-manifold vertices: " + std::to_string(d.nonmanifold_vertices));
  if (d.inconsistent_edges)
    out.push_back("inconsistent orientation: " +
                  plural(d.inconsistent_edges, "edge joins", "edges join") +
                  " faces of opposite orientation");
  if (d.self_intersecting_pairs > 0)
    out.push_back("self-intersections: " + plural(d.self_intersecting_pairs, "face pair", "face pairs"));
  if (d.zero_volume) out.push_back("zero volume: the surface encloses no space");
  return out;
}

MeshCheck fail(MeshCheck check, const std::string& name, const std::string& extra = "") {
  std::vector<std::string> parts = describe(check.report.defects);
  std::string text;
  for (const auto& p : parts) text += (text.empty() ? "" : "; ") + p;
  if (!extra.empty()) text += extra;
  check.report.valid = false;
  check.report.verdict = text;
  check.mesh.reset();
  check.error = make_error(ErrorCode::InvalidInput, name + ": " + text);
  return check;
}

}  // namespace

MeshCheck check_mesh(RawMesh raw, bool weld_by_position, const std::string& name,
                     const LoadOptions& options) {
  MeshCheck check;
  MeshReport& r = check.report;
  MeshDefects& d = r.defects;
  r.file_vertices = static_cast<int64_t>(raw.vertices.size());
  r.file_triangles = static_cast<int64_t>(raw.triangles.size());
  r.unit_mm = millimetres_per(options.unit) * options.scale;
  d.short_polygons = raw.short_polygons;
  for (const Vec3& p : raw.vertices) d.nonfinite_vertices += is_finite(p) ? 0 : 1;
  const auto nv = static_cast<int64_t>(raw.vertices.size());
  for (const auto& t : raw.triangles)
    for (int64_t v : t) d.bad_indices += (v < 0 || v >= nv) ? 1 : 0;
  if (nv > INT32_MAX || raw.triangles.size() > static_cast<size_t>(INT32_MAX))
    return fail(std::move(check), name, "more than 2^31 vertices or faces");
  if (d.nonfinite_vertices || d.bad_indices || d.short_polygons) return fail(std::move(check), name);
  if (options.fit_longest_mm > 0 && !raw.triangles.empty()) {
    Vec3 lo = raw.vertices[size_t(raw.triangles[0][0])], hi = lo;
    for (const auto& t : raw.triangles)
      for (int64_t v : t)
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], raw.vertices[size_t(v)][a]);
          hi[a] = std::max(hi[a], raw.vertices[size_t(v)][a]);
        }
    const double longest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    if (longest > 0) r.unit_mm = options.fit_longest_mm / longest;
  }

  TriMesh mesh;
  mesh.vertices.reserve(raw.vertices.size());
  for (const Vec3& p : raw.vertices) mesh.vertices.push_back(p * r.unit_mm);
  mesh.triangles.reserve(raw.triangles.size());
  for (const auto& t : raw.triangles)
    mesh.triangles.push_back({static_cast<int32_t>(t[0]), static_cast<int32_t>(t[1]), static_cast<int32_t>(t[2])});
  raw = RawMesh{};
  for (const Vec3& p : mesh.vertices)
    if (!is_finite(p)) {
      d.nonfinite_vertices = 1;
      return fail(std::move(check), name, " (after scaling to mm)");
    }

  const detail::WeldStats weld = detail::weld_vertices(mesh, weld_by_position);
  r.welded_vertices = weld.merged;
  r.unreferenced_vertices = weld.unreferenced;

  detail::Topology topo = detail::analyze_topology(mesh);
  d.degenerate_faces = topo.degenerate_faces;
  d.boundary_edges = topo.boundary_edges;
  d.holes = topo.holes;
  d.nonmanifold_edges = topo.nonmanifold_edges;
  d.nonmanifold_vertices = topo.nonmanifold_vertices;
  d.inconsistent_edges = topo.inconsistent_edges;
  r.input_vertices = r.vertices = static_cast<int64_t>(mesh.vertices.size());
  r.input_triangles = r.triangles = static_cast<int64_t>(mesh.triangles.size());
  r.components = topo.components;
  r.genus = topo.is_closed_manifold_oriented() ? topo.genus : -1;
  r.bbox_mm = bounding_box(mesh.vertices);
  if (!topo.is_closed_manifold_oriented()) {
    r.volume_mm3 = signed_volume(mesh);
    return fail(std::move(check), name);
  }

  // A surface that encloses nothing (flat, or every component squashed) is named as such
  // before any other geometric check; |volume| per component, so orientation cannot cancel.
  const Vec3 size = r.bbox_mm.size();
  const double extent = std::max({size.x, size.y, size.z});
  const double min_volume = 1e-9 * extent * extent * extent;
  double enclosed = 0;
  for (double v : component_volumes(mesh, topo)) enclosed += std::abs(v);
  if (!(enclosed > min_volume)) {
    d.zero_volume = true;
    r.volume_mm3 = 0;
    return fail(std::move(check), name);
  }

  // Self-intersections first: the nesting test that orients components assumes disjoint
  // surfaces, and a fold repaired here may change nothing else.
  const bool defer = options.defer_self_intersections && mesh.triangles.size() < options.defer_below_faces;
  check.self_intersections_deferred = defer;
  auto si = defer ? Result<cgal::SelfIntersections>(cgal::SelfIntersections{}) : cgal::find_self_intersections(mesh);
  if (!si) {
    check.error = si.error();
    r.verdict = si.error().message;
    return check;
  }
  d.self_intersecting_pairs = si.value().pairs;
  if (d.self_intersecting_pairs > 0) {
    const auto involved = static_cast<int64_t>(si.value().faces.size());
    const auto limit = std::min<int64_t>(
        kMaxRepairFaces,
        std::max<int64_t>(8, static_cast<int64_t>(options.max_repair_face_fraction *
                                                  static_cast<double>(mesh.triangles.size()))));
    if (!options.repair) return fail(std::move(check), name, " (repair disabled by --no-repair)");
    if (involved > limit)
      return fail(std::move(check), name,
                  " (" + std::to_string(involved) + " faces involved; repair is limited to " +
                      std::to_string(limit) + ")");
    auto repaired = cgal::repair_self_intersections(mesh);
    if (!repaired) return fail(std::move(check), name, " (" + repaired.error().message + ")");
    // Re-validate the patched mesh from scratch; it must pass without further repair.
    LoadOptions again = options;
    again.repair = false;
    again.unit = LengthUnit::Millimetre;
    again.scale = 1.0;
    again.fit_longest_mm = 0;
    RawMesh patched;
    patched.vertices = repaired.value().mesh.vertices;
    for (const auto& t : repaired.value().mesh.triangles) patched.triangles.push_back({t[0], t[1], t[2]});
    MeshCheck second = check_mesh(std::move(patched), false, name, again);
    if (!second.mesh) return fail(std::move(check), name, " (repair left: " + second.report.verdict + ")");
    MeshReport fixed = second.report;
    fixed.file_vertices = r.file_vertices;
    fixed.file_triangles = r.file_triangles;
    fixed.welded_vertices = r.welded_vertices;
    fixed.input_vertices = r.input_vertices;
    fixed.input_triangles = r.input_triangles;
    fixed.unreferenced_vertices = r.unreferenced_vertices;
    fixed.unit_mm = r.unit_mm;
    fixed.defects.self_intersecting_pairs = d.self_intersecting_pairs;  // what the input had
    fixed.repaired_faces_removed = repaired.value().faces_removed;
    fixed.repaired_faces_added = repaired.value().faces_added;
    fixed.warnings.push_back("repaired " + plural(d.self_intersecting_pairs, "self-intersecting face pair", "self-intersecting face pairs") +
                             ": " + std::to_string(fixed.repaired_faces_removed) + " faces removed, " +
                             std::to_string(fixed.repaired_faces_added) + " added");
    fixed.verdict = "ok (repaired)";
    check.report = std::move(fixed);
    check.mesh = std::move(second.mesh);
    return check;
  }
  r.flipped_components = orient_components(mesh, topo);
  if (r.flipped_components > 0)
    r.warnings.push_back(r.flipped_components == r.components
                             ? "faces were oriented inwards: all faces flipped"
                             : plural(r.flipped_components, "component was", "components were") +
                                   " oriented inwards: flipped");
  r.volume_mm3 = signed_volume(mesh);
  if (!(r.volume_mm3 > min_volume)) {
    d.zero_volume = true;
    return fail(std::move(check), name);
  }
  r.solids = list_solids(mesh, topo);

  if (defer) d.self_intersecting_pairs = -1;  // the caller's test
  r.valid = true;
  r.verdict = "ok";
  check.mesh = std::move(mesh);
  return check;
}

MeshCheck check_mesh_file(const std::string& path, const LoadOptions& options) {
  const std::string name = std::filesystem::path(path).filename().string();
  auto read = io::read_mesh_file(path);
  if (!read) {
    MeshCheck check;
    check.report.path = path;
    check.report.verdict = read.error().message.substr(std::min(read.error().message.size(), name.size() + 2));
    check.error = read.error();
    return check;
  }
  io::ReadMesh file = std::move(read).value();
  MeshCheck check = check_mesh(std::move(file.mesh), file.weld_by_position, name, options);
  check.report.path = path;
  check.report.format = io::format_name(file.format);
  check.report.warnings.insert(check.report.warnings.begin(), file.warnings.begin(), file.warnings.end());
  return check;
}

Result<LoadedMesh> load_mesh(const std::string& path, const LoadOptions& options) {
  MeshCheck check = check_mesh_file(path, options);
  if (check.error && check.self_intersections_deferred) {
    // A check after the test failed: reported as the full check reports it (a
    // self-intersection found first, or the repair it leads to, would change what comes
    // after). A defect found before the test is the full check's already.
    LoadOptions full = options;
    full.defer_self_intersections = false;
    check = check_mesh_file(path, full);
  }
  if (check.error) return *check.error;
  return LoadedMesh{std::move(*check.mesh), std::move(check.report)};
}

Result<int64_t> self_intersecting_pairs(const TriMesh& mesh, bool one_thread) {
  auto si = one_thread ? cgal::find_self_intersections(mesh, std::numeric_limits<size_t>::max())
                       : cgal::find_self_intersections(mesh);
  if (!si) return si.error();
  return si.value().pairs;
}

}  // namespace interlock
