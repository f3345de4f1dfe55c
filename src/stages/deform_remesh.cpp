// deform_remesh.cpp — the deformation's remeshing: which faces around the voxels to fix are
// remeshed, CGAL's isotropic remeshing of them checked for folds (and mended), and the
// cell marks both use.
#include "stages/deform_remesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_set>

namespace interlock::detail {
namespace {

/// The cells (clamped to the grid) that face f's bounding box meets: lo..hi per axis.
void face_cell_range(const TriMesh& mesh, const GridSpec& spec, size_t f, int lo[3], int hi[3]) {
  const double h = spec.voxel_size;
  for (int a = 0; a < 3; ++a) {
    double mn = INFINITY, mx = -INFINITY;
    for (int32_t v : mesh.triangles[f]) {
      mn = std::min(mn, mesh.vertices[size_t(v)][a]);
      mx = std::max(mx, mesh.vertices[size_t(v)][a]);
    }
    lo[a] = std::clamp(int(std::floor((mn - spec.origin[a]) / h)), 0, spec.dims[size_t(a)] - 1);
    hi[a] = std::clamp(int(std::floor((mx - spec.origin[a]) / h)), 0, spec.dims[size_t(a)] - 1);
  }
}

/// Marks the cells that face f's bounding box meets.
void mark_face_cells(const TriMesh& mesh, const GridSpec& spec, int32_t f, std::vector<uint8_t>& marks) {
  int lo[3], hi[3];
  face_cell_range(mesh, spec, size_t(f), lo, hi);
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) marks[size_t(spec.cell_index(x, y, z))] = 1;
}

}  // namespace

/// Marks `cell` and its 26 neighbours.
void mark_around(const GridSpec& spec, int64_t cell, std::vector<uint8_t>& marks) {
  const auto c = spec.cell_coords(CellIndex(cell));
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c[0] + dx, y = c[1] + dy, z = c[2] + dz;
        if (x < 0 || y < 0 || z < 0 || x >= spec.dims[0] || y >= spec.dims[1] || z >= spec.dims[2]) continue;
        marks[size_t(spec.cell_index(x, y, z))] = 1;
      }
}

namespace {

/// A face as its three points, rotated so the smallest comes first (orientation kept).
struct FaceKey {
  std::array<double, 9> c;
  bool operator==(const FaceKey& o) const { return std::memcmp(c.data(), o.c.data(), sizeof c) == 0; }
};

struct FaceKeyHash {
  size_t operator()(const FaceKey& k) const {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (double d : k.c) {
      uint64_t b;
      std::memcpy(&b, &d, 8);
      h = (h ^ b) * 0xC2B2AE3D27D4EB4Full;
      h ^= h >> 29;
    }
    return size_t(h);
  }
};

FaceKey face_key(const TriMesh& mesh, size_t f) {
  std::array<std::array<double, 3>, 3> p;
  for (int k = 0; k < 3; ++k) {
    const Vec3& v = mesh.vertices[size_t(mesh.triangles[f][size_t(k)])];
    p[size_t(k)] = {v.x + 0.0, v.y + 0.0, v.z + 0.0};
  }
  const size_t first = size_t(std::min_element(p.begin(), p.end()) - p.begin());
  FaceKey key;
  for (size_t k = 0; k < 3; ++k)
    for (size_t a = 0; a < 3; ++a) key.c[3 * k + a] = p[(first + k) % 3][a];
  return key;
}

}  // namespace

void mark_new_faces(const TriMesh& before, const TriMesh& after, const GridSpec& spec, std::vector<uint8_t>& marks) {
  std::unordered_set<FaceKey, FaceKeyHash> old;
  old.reserve(before.triangles.size());
  for (size_t f = 0; f < before.triangles.size(); ++f) old.insert(face_key(before, f));
  for (size_t f = 0; f < after.triangles.size(); ++f)
    if (!old.count(face_key(after, f))) mark_face_cells(after, spec, int32_t(f), marks);
}

/// Faces whose bounding box meets a marked cell.
std::vector<int32_t> faces_in_marked_cells(const TriMesh& mesh, const GridSpec& spec, const std::vector<uint8_t>& marks) {
  std::vector<int32_t> out;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    int lo[3], hi[3];
    face_cell_range(mesh, spec, f, lo, hi);
    bool hit = false;
    for (int z = lo[2]; z <= hi[2] && !hit; ++z)
      for (int y = lo[1]; y <= hi[1] && !hit; ++y)
        for (int x = lo[0]; x <= hi[0] && !hit; ++x) hit = marks[size_t(spec.cell_index(x, y, z))];
    if (hit) out.push_back(int32_t(f));
  }
  return out;
}

/// CGAL's isotropic remeshing of `faces`, checked before anything moves: its vertices slide
/// over the surface, and on a coarse input two nearly touching sheets can come to cross (the
/// 902-face rabbit of Table 1 at 200 mm, grid 16: on 17 of seeds 1-40, a handful of faces).
/// The faces around `cells` of a patch the remesher refined, and every face it changed, are
/// checked; the cells the crossing faces meet are remeshed again (a few dozen faces; once
/// mended all 17), at most `mendings` times. A fold still there is a GeometryFailure, the caller's cue to split
/// edges instead, found before the moves, resampling and final check that a folded surface
/// would only fail at the end.
/// `checker` is left holding the result; `mended` counts the re-remeshings, and the cells of
/// every face the remeshing and its mendings changed are marked in `changed_cells` (for the
/// final check).
Result<TriMesh> remesh_without_folds(const TriMesh& mesh, const std::vector<int32_t>& faces, const GridSpec& spec,
                                     const std::vector<CellIndex>& cells, double target_edge, int iterations,
                                     int mendings, bool every, std::unique_ptr<cgal::SurfaceChecker>& checker,
                                     int64_t& mended, std::vector<uint8_t>& changed_cells) {
  auto remeshed = cgal::remesh_isotropic(mesh, faces, target_edge, iterations);
  if (!remeshed) return remeshed.error();
  TriMesh out = std::move(remeshed).value();
  // Every face the remeshing changed: its patch, and the faces outside it that its splits
  // of the patch's border edges and moves of its border vertices touched.
  std::vector<uint8_t> changed(size_t(spec.cell_count()), 0);
  mark_new_faces(mesh, out, spec, changed);
  auto report_changed = [&] {
    for (size_t c = 0; c < changed.size(); ++c) changed_cells[c] = changed_cells[c] || changed[c];
  };
  report_changed();
  // Only where the remesher refined coarse faces: a patch of at least 4x the faces it was
  // (round 0 on Table 1's grids, seeds 1-3: the rabbit 20x; the Duck 2x; Bimba, Bunny, Max
  // Planck and the Buddha head 0.3-0.8x, coarsened; none of those folded on seeds 1-4),
  // unless `every`: elsewhere a fold is still found by the check at the end of the
  // deformation (Max Planck at its Table 1 grid, seeds 21 and 37 of 1-40), whose failure
  // brings the deformation back with `every` set; checking every remeshing costs Bimba,
  // the Bunny and the Buddha head 0.05-0.09 s of their 0.12-0.54 s remeshing.
  constexpr int64_t kCoarseRefinement = 4;
  const int64_t patch = int64_t(out.triangles.size()) - int64_t(mesh.triangles.size()) + int64_t(faces.size());
  if (!every && patch < kCoarseRefinement * int64_t(faces.size())) {
    checker.reset();
    return out;
  }
  std::vector<uint8_t> check = changed;
  for (CellIndex c : cells) mark_around(spec, c, check);
  for (int attempt = 0;; ++attempt) {
    checker = std::make_unique<cgal::SurfaceChecker>(out);
    const std::vector<int32_t> near = faces_in_marked_cells(out, spec, check);
    if (!checker->any_intersection(near)) return out;
    if (attempt >= mendings) break;
    std::vector<uint8_t> again(size_t(spec.cell_count()), 0);
    for (int32_t f : checker->intersecting_faces(near)) mark_face_cells(out, spec, f, again);
    auto mend = cgal::remesh_isotropic(out, faces_in_marked_cells(out, spec, again), target_edge, iterations);
    if (!mend) return mend.error();
    std::fill(changed.begin(), changed.end(), 0);
    mark_new_faces(out, mend.value(), spec, changed);
    report_changed();
    out = std::move(mend).value();
    ++mended;
    check = changed;  // only the faces the mending changed can have come to cross
  }
  checker.reset();
  return make_error(ErrorCode::GeometryFailure, "isotropic remeshing folded the surface");
}


/// Every face that meets an undesired voxel or one of its 26 neighbours. All of them, not
/// only the coarse ones: input meshes (decimated ones especially) hold slivers and nearly
/// folded fans that Eq. (1)'s smallest push turns into self-intersections, and remeshing
/// replaces them with regular triangles.
/// Cells already remeshed (`done`) are skipped: their triangles are regular already.
std::vector<int32_t> faces_to_remesh(const TriMesh& mesh, const GridSpec& spec, const std::vector<CellIndex>& cells,
                                     std::vector<uint8_t>& done, double target_edge) {
  std::vector<uint8_t> near(size_t(spec.cell_count()), 0);
  for (CellIndex c : cells) mark_around(spec, c, near);
  bool any = false;
  for (size_t c = 0; c < near.size(); ++c) {
    if (done[c]) near[c] = 0;
    any = any || near[c];
    done[c] = done[c] || near[c];
  }
  if (!any) return {};
  // A surface already four times finer than the target (most faces' longest edge below a
  // quarter of it) is left as it is: a finely tessellated input (a 1M-triangle Buddha
  // head) needs no remeshing for Eq. (1), and the remesher would coarsen it, leaving
  // needles that later break the CSG. (A selection of only the coarse faces scattered
  // among fine ones makes CGAL's remesher throw: it is all or nothing.)
  std::vector<int32_t> out = faces_in_marked_cells(mesh, spec, near);
  const double fine2 = 0.25 * 0.25 * target_edge * target_edge;
  size_t fine = 0;
  for (int32_t f : out) {
    const auto& t = mesh.triangles[size_t(f)];
    double longest = 0;
    for (int e = 0; e < 3; ++e) {
      const Vec3 d = mesh.vertices[size_t(t[size_t(e)])] - mesh.vertices[size_t(t[size_t((e + 1) % 3)])];
      longest = std::max(longest, dot(d, d));
    }
    fine += longest < fine2;
  }
  if (2 * fine > out.size()) out.clear();
  return out;
}

}  // namespace interlock::detail
