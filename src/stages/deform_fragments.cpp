// deform_fragments.cpp — Eq. (1) of the paper, voxel by voxel, with local re-sampling.
#include "interlock/deform_fragments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "cgal/surface_ops.h"
#include "interlock/parallel.h"
#include "interlock/timer.h"
#include "detail/ray_parity.h"
#include "detail/split_long_edges.h"
#include "detail/voxel_components.h"
#include "stages/deform_remesh.h"

namespace interlock {
namespace {

using detail::faces_in_marked_cells;
using detail::faces_to_remesh;
using detail::mark_around;
using detail::remesh_without_folds;

/// Triangles per voxel column and vertices per voxel, valid while no vertex has moved more
/// than `margin` since they were built.
class SpatialIndex {
 public:
  SpatialIndex(const TriMesh& mesh, const GridSpec& spec, double margin) : spec_(spec), margin_(margin) {
    const int nx = spec.dims[0], ny = spec.dims[1];
    columns_.assign(size_t(nx) * ny, {});
    const double h = spec.voxel_size;
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
      for (int32_t v : t)
        for (int a = 0; a < 2; ++a) {
          lo[a] = std::min(lo[a], mesh.vertices[size_t(v)][a]);
          hi[a] = std::max(hi[a], mesh.vertices[size_t(v)][a]);
        }
      const int x0 = std::max(0, int(std::floor((lo[0] - margin - spec.origin.x) / h)));
      const int x1 = std::min(nx - 1, int(std::floor((hi[0] + margin - spec.origin.x) / h)));
      const int y0 = std::max(0, int(std::floor((lo[1] - margin - spec.origin.y) / h)));
      const int y1 = std::min(ny - 1, int(std::floor((hi[1] + margin - spec.origin.y) / h)));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) columns_[size_t(y * nx + x)].push_back(int32_t(f));
    }
    const int64_t cells = spec.cell_count();
    vertex_start_.assign(size_t(cells + 1), 0);
    std::vector<int64_t> cell_of(mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
      cell_of[v] = cell_containing(mesh.vertices[v]);
      ++vertex_start_[size_t(cell_of[v] + 1)];
    }
    for (int64_t c = 0; c < cells; ++c) vertex_start_[size_t(c + 1)] += vertex_start_[size_t(c)];
    vertices_.resize(mesh.vertices.size());
    std::vector<int64_t> fill(vertex_start_.begin(), vertex_start_.end() - 1);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) vertices_[size_t(fill[size_t(cell_of[v])]++)] = int32_t(v);
  }
  const std::vector<int32_t>& column(int x, int y) const { return columns_[size_t(y * spec_.dims[0] + x)]; }
  /// Vertices indexed in one cell.
  template <class F>
  void for_vertices_in(int64_t cell, F&& f) const {
    for (int64_t k = vertex_start_[size_t(cell)]; k < vertex_start_[size_t(cell + 1)]; ++k) f(vertices_[size_t(k)]);
  }
  int64_t cell_of(Vec3 p) const { return cell_containing(p); }
  double margin() const { return margin_; }
  /// Every vertex within `radius` (+ margin) of `c`, as indexed.
  template <class F>
  void for_vertices_near(Vec3 c, double radius, F&& f) const {
    const double h = spec_.voxel_size, r = radius + margin_;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, int(std::floor((c[a] - r - spec_.origin[a]) / h)));
      hi[a] = std::min(spec_.dims[size_t(a)] - 1, int(std::floor((c[a] + r - spec_.origin[a]) / h)));
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const int64_t cell = spec_.cell_index(x, y, z);
          for (int64_t k = vertex_start_[size_t(cell)]; k < vertex_start_[size_t(cell + 1)]; ++k) f(vertices_[size_t(k)]);
        }
  }

 private:
  int64_t cell_containing(Vec3 p) const {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(int(std::floor((p[a] - spec_.origin[a]) / spec_.voxel_size)), 0, spec_.dims[size_t(a)] - 1);
    return spec_.cell_index(c[0], c[1], c[2]);
  }
  GridSpec spec_;
  double margin_;
  std::vector<std::vector<int32_t>> columns_;
  std::vector<int64_t> vertex_start_;
  std::vector<int32_t> vertices_;
};

/// The solid lattice points of one voxel and their connected pieces.
struct LocalShape {
  std::vector<uint8_t> solid;
  std::vector<int32_t> label;
  std::vector<int64_t> piece_size;
  bool any_inside = false;
  int pieces() const { return int(piece_size.size()); }
};

LocalShape sample_voxel(const TriMesh& mesh, const SpatialIndex& index, const GridSpec& spec, int x, int y, int z) {
  const int k = spec.subsamples_per_axis, n = k + 1;
  detail::LatticeBlock block;
  block.i = {int64_t(x) * k, int64_t(x) * k + k};
  block.j = {int64_t(y) * k, int64_t(y) * k + k};
  block.k = {int64_t(z) * k, int64_t(z) * k + k};
  const std::vector<SampleState> states = detail::sample_lattice_block(mesh, &index.column(x, y), spec, block);
  LocalShape s;
  s.solid.resize(states.size());
  for (size_t p = 0; p < states.size(); ++p) {
    s.solid[p] = states[p] != SampleState::Outside;
    s.any_inside = s.any_inside || states[p] == SampleState::Inside;
  }
  if (!s.any_inside) std::fill(s.solid.begin(), s.solid.end(), 0);  // only touching: empty
  const int count = detail::label_components(s.solid, n, s.label);
  s.piece_size.assign(size_t(count), 0);
  for (int32_t l : s.label)
    if (l >= 0) ++s.piece_size[size_t(l)];
  return s;
}

struct Fragment {
  Vec3 centroid, normal;
  double radius = 0;
  bool valid = false;
};

/// Vc, N and r of the surface around the lattice points `in_piece` of voxel (x, y, z).
Fragment describe_fragment(const TriMesh& mesh, const SpatialIndex& index, const GridSpec& spec, int x, int y, int z,
                           const std::vector<uint8_t>& in_piece) {
  const int k = spec.subsamples_per_axis, n = k + 1;
  const double s = spec.sample_spacing();
  const Vec3 base = spec.cell_min(x, y, z);
  auto near_piece = [&](Vec3 p) {
    const int a = int(std::lround((p.x - base.x) / s)), b = int(std::lround((p.y - base.y) / s)),
              c = int(std::lround((p.z - base.z) / s));
    for (int dc = -1; dc <= 1; ++dc)
      for (int db = -1; db <= 1; ++db)
        for (int da = -1; da <= 1; ++da) {
          const int aa = a + da, bb = b + db, cc = c + dc;
          if (aa < 0 || bb < 0 || cc < 0 || aa >= n || bb >= n || cc >= n) continue;
          if (in_piece[size_t((cc * n + bb) * n + aa)]) return true;
        }
    return false;
  };
  Fragment fr;
  double area_sum = 0;
  Vec3 weighted_centroid, weighted_normal;
  std::vector<int32_t> related;
  const double z_lo = base.z - s, z_hi = base.z + spec.voxel_size + s;
  // Pass 0: faces centred in this voxel next to the piece's lattice points (the fragment's
  // own surface). Pass 1, when a fragment sits at a voxel edge or corner and its faces are
  // centred in the neighbours: any face with a corner or centre next to the piece.
  for (int pass = 0; pass < 2 && related.empty(); ++pass) {
    for (int32_t f : index.column(x, y)) {
      const auto& t = mesh.triangles[size_t(f)];
      const Vec3 &A = mesh.vertices[size_t(t[0])], &B = mesh.vertices[size_t(t[1])], &C = mesh.vertices[size_t(t[2])];
      if (std::max({A.z, B.z, C.z}) < z_lo || std::min({A.z, B.z, C.z}) > z_hi) continue;  // far along the column
      const Vec3 centroid = (A + B + C) * (1.0 / 3.0);
      if (pass == 0) {
        const Vec3 rel = centroid - base;
        const double lo = -0.5 * s, hi = spec.voxel_size + 0.5 * s;
        if (rel.x < lo || rel.y < lo || rel.z < lo || rel.x > hi || rel.y > hi || rel.z > hi) continue;
        if (!near_piece(centroid)) continue;
      } else if (!near_piece(centroid) && !near_piece(A) && !near_piece(B) && !near_piece(C)) {
        continue;
      }
      const Vec3 cr = cross(B - A, C - A);
      const double area = 0.5 * norm(cr);
      area_sum += area;
      weighted_centroid = weighted_centroid + centroid * area;
      weighted_normal = weighted_normal + cr * 0.5;
      related.push_back(f);
    }
  }
  if (area_sum <= 0 || norm(weighted_normal) <= 0) return fr;
  fr.centroid = weighted_centroid * (1.0 / area_sum);
  fr.normal = weighted_normal * (1.0 / norm(weighted_normal));
  for (int32_t f : related)
    for (int32_t v : mesh.triangles[size_t(f)]) fr.radius = std::max(fr.radius, norm(mesh.vertices[size_t(v)] - fr.centroid));
  fr.valid = fr.radius > 0;
  return fr;
}

std::vector<CellIndex> undesired_cells(const VoxelGrid& grid) {
  std::vector<CellIndex> out;
  for (size_t c = 0; c < grid.cells.size(); ++c)
    if (grid.cells[c].undesired()) out.push_back(CellIndex(c));
  return out;
}

/// Faces incident to each vertex (CSR), for the faces around a moved region.
struct VertexFaces {
  std::vector<int64_t> start;
  std::vector<int32_t> faces;
  explicit VertexFaces(const TriMesh& m) : start(m.vertices.size() + 1, 0) {
    for (const auto& t : m.triangles)
      for (int32_t v : t) ++start[size_t(v) + 1];
    for (size_t v = 0; v < m.vertices.size(); ++v) start[v + 1] += start[v];
    faces.resize(size_t(start.back()));
    std::vector<int64_t> fill(start.begin(), start.end() - 1);
    for (size_t f = 0; f < m.triangles.size(); ++f)
      for (int32_t v : m.triangles[f]) faces[size_t(fill[size_t(v)]++)] = int32_t(f);
  }
};

Box3 empty_box() { return {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}}; }

/// Grows `box` by face f's corners.
void add_face(const TriMesh& mesh, int32_t f, Box3& box) {
  for (int32_t w : mesh.triangles[size_t(f)])
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], mesh.vertices[size_t(w)][a]);
      box.max[a] = std::max(box.max[a], mesh.vertices[size_t(w)][a]);
    }
}

Box3 face_box(const TriMesh& mesh, int32_t f) {
  Box3 b = empty_box();
  add_face(mesh, f, b);
  return b;
}

/// Whether the boxes overlap or come within `pad` (boxes that only touch meet).
bool boxes_meet(const Box3& a, const Box3& b, double pad) {
  for (int k = 0; k < 3; ++k)
    if (a.max[k] < b.min[k] - pad || a.min[k] > b.max[k] + pad) return false;
  return true;
}

}  // namespace

const char* remesh_method_name(RemeshMethod m) { return m == RemeshMethod::Split ? "split" : "isotropic"; }

Result<DeformedModel> deform_fragments(TriMesh mesh, VoxelGrid grid, const DeformOptions& options,
                                       const SampleOptions& sample_options) {
  DeformedModel out;
  DeformReport& rep = out.report;
  rep.remesh = options.remesh;
  rep.tiny_before = grid.count_tiny();
  rep.disconnected_before = grid.count_disconnected();
  const GridSpec spec = grid.spec;
  const double h = spec.voxel_size;
  const TriMesh input = mesh;
  std::vector<CellIndex> pending = undesired_cells(grid);
  if (!options.enabled || pending.empty()) {
    rep.tiny_after = rep.tiny_before;
    rep.disconnected_after = rep.disconnected_before;
    rep.faces_after = int64_t(mesh.triangles.size());
    out.mesh = std::move(mesh);
    out.grid = std::move(grid);
    return out;
  }
  const int k = spec.subsamples_per_axis, n = k + 1;
  const double target_edge = options.remesh_edge_samples * spec.sample_spacing();
  std::vector<uint8_t> changed_cells(size_t(spec.cell_count()), 0);  // where the surface moved
  std::vector<uint8_t> remeshed_cells(size_t(spec.cell_count()), 0);
  std::vector<uint8_t> remeshed_around(size_t(spec.cell_count()), 0);  // where remeshing changed faces
  std::vector<Box3> moved_boxes;  // around every fragment move kept
  // CGAL's copy of the mesh for the self-intersection checks, and the vertex-face incidence:
  // rebuilt only when remeshing changes the connectivity.
  std::unique_ptr<cgal::SurfaceChecker> checker;
  std::unique_ptr<VertexFaces> incident;
  std::vector<std::array<double, 3>> on_input;  // positions on the input surface, sorted
  for (int round = 0; round < options.max_rounds && !pending.empty(); ++round) {
    rep.rounds = round + 1;
    // Fine, regular triangles around the voxels to fix, so Eq. (1) moves only local surface.
    Stopwatch watch;
    const std::vector<int32_t> coarse = faces_to_remesh(mesh, spec, pending, remeshed_cells, target_edge);
    if (!coarse.empty()) {
      if (options.remesh == RemeshMethod::Split) {
        // CGAL's remesher splits what is longer than 4/3 of its target: the same bound. (The
        // pieces of a split face lie in it: splitting cannot make a fold to check for.)
        if (!detail::split_long_edges(mesh, coarse, 4.0 / 3.0 * target_edge).complete)
          return make_error(ErrorCode::GeometryFailure, "splitting long edges did not finish");
        checker.reset();
      } else {
        const int64_t folds_before = rep.folds_remeshed;
        auto remeshed = remesh_without_folds(mesh, coarse, spec, pending, target_edge, options.remesh_iterations,
                                             options.remesh_mendings, options.check_every_remesh, checker,
                                             rep.folds_remeshed, remeshed_around);
        if (!remeshed) return remeshed.error();
        // remeshed_around now holds every face the remeshing changed, which reach past the
        // cells around `pending` (Max Planck, Table 1's grid, seeds 21 and 37: a fold there
        // once reached the CSG unchecked).
        mesh = std::move(remeshed).value();
        // The first remeshing of the input projects every vertex it places onto the input's
        // triangles (CGAL's do_project; mended patches project onto the remeshed surface
        // instead, so not then): a vertex still at one of these positions at the end lies
        // on the input surface, up to rounding (below 1e-13 mm on Table 1's models).
        if (round == 0 && rep.folds_remeshed == folds_before) {
          on_input.reserve(mesh.vertices.size());
          for (const Vec3& p : mesh.vertices) on_input.push_back({p.x, p.y, p.z});
          std::sort(on_input.begin(), on_input.end());
        }
      }
      rep.faces_remeshed += int64_t(coarse.size());
      for (CellIndex c : pending) mark_around(spec, c, remeshed_around);
      for (size_t c = 0; c < remeshed_around.size(); ++c) changed_cells[c] = changed_cells[c] || remeshed_around[c];
      incident.reset();
    }
    if (!checker) checker = std::make_unique<cgal::SurfaceChecker>(mesh);
    if (!incident) incident = std::make_unique<VertexFaces>(mesh);
    rep.seconds_remesh += watch.lap();
    auto index = std::make_unique<SpatialIndex>(mesh, spec, 0.5 * h);
    std::vector<int64_t> stamp(mesh.vertices.size(), -1), face_stamp(mesh.triangles.size(), -1);
    double drift = 0;  // bound on any vertex's motion since `index` was built
    for (CellIndex cell : pending) {
      const auto xyz = spec.cell_coords(cell);
      const bool tiny = grid.cells[size_t(cell)].tiny;
      std::vector<std::pair<int32_t, Vec3>> saved;  // first position of every vertex this cell moves
      for (int it = 0; it < options.max_iterations; ++it) {
        if (drift > index->margin()) {
          index = std::make_unique<SpatialIndex>(mesh, spec, 0.5 * h);
          drift = 0;
        }
        LocalShape local = sample_voxel(mesh, *index, spec, xyz[0], xyz[1], xyz[2]);
        if (local.pieces() == 0) break;            // the fragment is gone: the voxel is empty
        if (!tiny && local.pieces() <= 1) break;   // one piece left: connected
        // The piece to push out: everything of a tiny voxel, else the smallest piece.
        int victim = -1;
        if (!tiny) {
          victim = 0;
          for (int p = 1; p < local.pieces(); ++p)
            if (local.piece_size[size_t(p)] < local.piece_size[size_t(victim)]) victim = p;
        }
        std::vector<uint8_t> in_piece(size_t(n) * n * n, 0);
        for (size_t p = 0; p < in_piece.size(); ++p)
          in_piece[p] = local.label[p] >= 0 && (victim < 0 || local.label[p] == victim);
        const Fragment fr = describe_fragment(mesh, *index, spec, xyz[0], xyz[1], xyz[2], in_piece);
        if (!fr.valid) break;
        ++rep.iterations;
        const double reach = 2 * fr.radius;
        double step_max = 0;
        index->for_vertices_near(fr.centroid, reach, [&](int32_t v) {
          Vec3& p = mesh.vertices[size_t(v)];
          const double dist = norm(p - fr.centroid);
          if (dist >= reach) return;
          if (stamp[size_t(v)] != cell) {
            stamp[size_t(v)] = cell;
            saved.emplace_back(v, p);
          }
          const double step = options.alpha * (reach - dist);
          p = p - fr.normal * step;
          step_max = std::max(step_max, step);
        });
        drift += step_max;
      }
      if (saved.empty()) continue;
      // Keep the motion only if the surface around it is still free of self-intersections;
      // where a fold of nearly touching sheets would result, undo it.
      std::vector<uint8_t> marks(size_t(spec.cell_count()), 0);
      for (const auto& [v, p0] : saved) {
        checker->set_point(v, mesh.vertices[size_t(v)]);
        mark_around(spec, index->cell_of(mesh.vertices[size_t(v)]), marks);
      }
      std::vector<int32_t> around;
      for (size_t c = 0; c < marks.size(); ++c) {
        if (!marks[c]) continue;
        index->for_vertices_in(int64_t(c), [&](int32_t v) {
          for (int64_t q = incident->start[size_t(v)]; q < incident->start[size_t(v) + 1]; ++q) {
            const int32_t f = incident->faces[size_t(q)];
            if (face_stamp[size_t(f)] == cell) continue;
            face_stamp[size_t(f)] = cell;
            around.push_back(f);
          }
        });
      }
      // Only a pair with a moved face can have come to intersect (the surface was free of
      // self-intersections before, and the final check below covers every change again): the
      // faces checked are those whose box meets the box of the faces around the moved
      // vertices. On the 1M-triangle Buddha head the 27 cells around a fragment hold some
      // 10^5 faces; a fragment's moved faces a few hundred.
      Box3 moved = empty_box();
      for (const auto& [v, p0] : saved)
        for (int64_t q = incident->start[size_t(v)]; q < incident->start[size_t(v) + 1]; ++q)
          add_face(mesh, incident->faces[size_t(q)], moved);
      around.erase(std::remove_if(around.begin(), around.end(),
                                  [&](int32_t f) { return !boxes_meet(face_box(mesh, f), moved, 1e-9 * h); }),
                   around.end());
      if (checker->any_intersection(around)) {
        for (const auto& [v, p0] : saved) {
          mesh.vertices[size_t(v)] = p0;
          checker->set_point(v, p0);
        }
        ++rep.fragments_reverted;
        continue;
      }
      ++rep.fragments_moved;
      moved_boxes.push_back(moved);
      for (size_t c = 0; c < marks.size(); ++c)
        if (marks[c]) changed_cells[c] = 1;
    }
    rep.seconds_deform += watch.lap();
    grid = sample_voxels(mesh, spec, sample_options);
    pending = undesired_cells(grid);
    rep.seconds_resample += watch.lap();
  }
  Stopwatch check_watch;
  rep.tiny_after = grid.count_tiny();
  rep.disconnected_after = grid.count_disconnected();
  rep.faces_after = int64_t(mesh.triangles.size());

  // The deformed surface must still be a valid solid: check every face that meets a cell
  // where the surface was remeshed or moved (a face that could touch a changed face must).
  const std::vector<int32_t> near_changes = faces_in_marked_cells(mesh, spec, changed_cells);
  // The displacement is measured at the vertices there that are not where an input vertex
  // is (those are on the input surface): on the 1M-triangle Buddha head 486k points went to
  // the distance queries before, 8.5 s, for the few thousand that moved.
  std::vector<std::array<double, 3>> input_points;
  input_points.reserve(input.vertices.size());
  for (const Vec3& p : input.vertices) input_points.push_back({p.x, p.y, p.z});
  std::sort(input_points.begin(), input_points.end());
  // Of the others, those still where the first remeshing projected them (on_input) are
  // measured only when no other point is farther than rounding from the input: they
  // cannot be the farthest then (the Buddha head's 9,462 points, 5,134 of them so).
  std::vector<uint8_t> seen(mesh.vertices.size(), 0);
  std::vector<Vec3> changed_points, projected_points;
  for (int32_t f : near_changes)
    for (int32_t v : mesh.triangles[size_t(f)])
      if (!seen[size_t(v)]) {
        seen[size_t(v)] = 1;
        const Vec3& p = mesh.vertices[size_t(v)];
        const std::array<double, 3> key{p.x, p.y, p.z};
        if (std::binary_search(input_points.begin(), input_points.end(), key)) continue;
        (std::binary_search(on_input.begin(), on_input.end(), key) ? projected_points : changed_points).push_back(p);
      }
  // Each move kept was checked against the faces its box meets, so only the remeshed
  // surface is new here; the faces meeting a move's box are checked again with it.
  std::vector<int32_t> to_check;
  {
    std::vector<uint8_t> in_remeshed(mesh.triangles.size(), 0);
    for (int32_t f : faces_in_marked_cells(mesh, spec, remeshed_around)) in_remeshed[size_t(f)] = 1;
    for (int32_t f : near_changes) {
      bool keep = in_remeshed[size_t(f)] != 0;
      const Box3 b = face_box(mesh, f);
      for (size_t m = 0; m < moved_boxes.size() && !keep; ++m) keep = boxes_meet(b, moved_boxes[m], 1e-9 * h);
      if (keep) to_check.push_back(f);
    }
  }
  // The two checks are independent and read-only: run them side by side (parallel_for:
  // one after the other with one worker; an exception comes out after both).
  bool folded = false;
  parallel_for(2, [&](size_t i) {
    if (i == 0) {
      folded = !to_check.empty() && checker->any_intersection(to_check);
      return;
    }
    rep.max_displacement_mm = cgal::max_distance_to_surface(input, changed_points);
    if (rep.max_displacement_mm < 1e-9 * h)
      rep.max_displacement_mm = std::max(rep.max_displacement_mm, cgal::max_distance_to_surface(input, projected_points));
  });
  if (folded)
    return make_error(ErrorCode::GeometryFailure, kDeformationFolded);
  rep.max_displacement_voxels = rep.max_displacement_mm / h;
  rep.seconds_check = check_watch.seconds();
  out.mesh = std::move(mesh);
  out.grid = std::move(grid);
  return out;
}

}  // namespace interlock
