// pipeline_geometry.cpp — stages 11-12 of the pipeline: clearance and part solids, CSG
// with the model, the checks on every part (clean, within the build volume, volumes).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "interlock/format_mm.h"
#include "interlock/parallel.h"
#include "interlock/pipeline.h"

#include "io/three_mf.h"

namespace interlock {

std::string part_file_name(int rank, int part_count) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "part_%0*d.stl", part_count >= 100 ? 3 : 2, rank);
  return buf;
}

std::vector<std::string> part_file_names(int part_count) {
  std::vector<std::string> names;
  for (int k = 1; k <= part_count; ++k) names.push_back(part_file_name(k, part_count));
  return names;
}

Status make_geometry(PipelineResult& r, const PipelineOptions& options, const std::function<void(const char*)>& done) {
  const PartLayout& layout = r.parts.layout;
  const double h = r.grid.voxel_size, c = options.solids.clearance_mm;
  // 11. Clearance (paper step 4): half of it off every voxel face shared with another part,
  //     none on the outer surface; the voxel solids reach past the surface elsewhere.
  if (c > kClearanceWarnFraction * h)
    r.warnings.push_back("the clearance (" + format_mm(c) + " mm) is more than " +
                         std::to_string(int(kClearanceWarnFraction * 100)) + "% of the voxel size (" +
                         format_mm(h) + " mm): parts lose much volume at their seams");
  INTERLOCK_TRY(std::vector<PartSolid> solids, build_part_solids(r.grid, layout, options.solids));
  r.mating_faces = 0;
  for (CellIndex cell = 0; cell < CellIndex(layout.labels.size()); ++cell)
    for (int d = 0; d < 6; d += 2) {
      const CellIndex nb = layout.neighbour(cell, d);
      r.mating_faces += nb >= 0 && layout.labels[size_t(cell)] > 0 && layout.labels[size_t(nb)] > 0 &&
                        layout.labels[size_t(cell)] != layout.labels[size_t(nb)];
    }
  r.split_vertices = 0;
  for (const PartSolid& s : solids) r.split_vertices += s.split_vertices;
  if (done) done("clearance");

  // 12. CSG: each solid intersected with the model, checked as its STL will hold it.
  // Crumbs below kCrumbVoxels voxel volumes are dropped (and reported): a bump of the
  // surface into a part's voxels between the sample points, or a fin clipped at a seam,
  // that the voxel analysis cannot see and so no layout can plan for.
  INTERLOCK_TRY(r.cut, cut_parts(r.model, solids, options.csg, crumb_volume_mm3(h)));
  if (r.cut.rounding_repairs > 0)
    r.warnings.push_back(std::to_string(r.cut.rounding_repairs) +
                         " float32-rounding folds or flat faces in the cut faces were repaired locally " +
                         "(CGAL remove_self_intersections, remove_degenerate_faces)");
  if (r.cut.slivers > 0)
    r.warnings.push_back("dropped " + std::to_string(r.cut.slivers) + (r.cut.slivers == 1 ? " loose crumb" : " loose crumbs") +
                         " of the model at the seams (" + format_mm(r.cut.sliver_volume_mm3) + " mm^3 in all)");
  if (Status st = place_parts_for_print(r, options); !st) return st;
  const double loss = r.cut.model_volume_mm3 - r.cut.parts_volume_mm3;
  if (c == 0 && std::abs(loss) > 1e-4 * r.cut.model_volume_mm3)
    r.warnings.push_back("the parts' volumes differ from the model's by " +
                         format_mm(100 * loss / r.cut.model_volume_mm3) + "% without clearance");
  if (r.cut.fallbacks > 0)
    r.warnings.push_back(std::to_string(r.cut.fallbacks) + " parts needed a slower CSG method (epeck or nef)");
  r.has_geometry = true;
  if (done) done("csg");
  return Ok{};
}

Status place_parts_for_print(PipelineResult& r, const PipelineOptions& options) {
  const PartLayout& layout = r.parts.layout;
  r.part_files.clear();
  for (int k = 1; k <= layout.part_count; ++k) {
    const CutPart& part = r.cut.parts[size_t(k - 1)];
    if (options.build_volume_mm[0] > 0) {
      std::array<double, 3> size{part.bbox.size().x, part.bbox.size().y, part.bbox.size().z};
      std::array<double, 3> limit = options.build_volume_mm;
      std::sort(size.begin(), size.end());
      std::sort(limit.begin(), limit.end());
      for (int a = 0; a < 3; ++a)
        if (size[size_t(a)] > limit[size_t(a)] + 1e-6)
          return make_error(ErrorCode::GeometryFailure, "part " + std::to_string(k) + " (" + std::to_string(size[0]) +
                                                            " x " + std::to_string(size[1]) + " x " + std::to_string(size[2]) +
                                                            " mm) does not fit the build volume after CSG");
    }
    r.part_files.push_back(part_file_name(k, layout.part_count));
  }
  // Print poses: each part turned (axis-aligned) to rest on its largest flat face, on the
  // bed's corner, within the build volume; rounded to what parts.3mf can hold (float32 on
  // a grid of about 1e-5 mm, which print/part_NN.stl then holds too) and checked so.
  // The parts are posed side by side (each reads only its own cut); the first failure in
  // part order is the one reported.
  const size_t n = size_t(layout.part_count);
  std::vector<PrintPose> poses(n);
  std::vector<std::string> failures(n);
  std::vector<int> repairs(n, 0);
  parallel_for(n, [&](size_t i) {
    const TriMesh& cut = r.cut.parts[i].mesh;
    const PrintPose first = orient_for_print(cut, options.build_volume_mm);
    if (!first.fits) {
      failures[i] = "fits the build volume in no print pose";
      return;
    }
    // Rounding the turned part rounds its coordinates anew, and a needle face of the cut
    // can come out degenerate (a 1M-triangle Buddha head's part 4): the settling flips or
    // collapses such faces away (CGAL). The other quarter turns about z that fit (the same
    // face on the bed) round differently; they are tried before the set of parts is given
    // up (that costs a whole new CSG).
    for (int q = 0; q < 4; ++q) {
      PrintPose pose = q == 0 ? first : turned_about_z(cut, first, q, options.build_volume_mm);
      if (!pose.fits) continue;
      pose.mesh = round_to_float(pose.mesh, io::three_mf_coordinate);
      int fixes = 0;
      const std::string d = settle_rounded_mesh(pose.mesh, fixes, io::three_mf_coordinate);
      if (d.empty()) {
        failures[i].clear();
        repairs[i] = fixes;
        poses[i] = std::move(pose);
        return;
      }
      if (q == 0) failures[i] = "in its print pose: " + d;  // the message names the first pose's defect
    }
  });
  for (size_t i = 0; i < n; ++i)
    if (!failures[i].empty()) return make_error(ErrorCode::GeometryFailure, "part " + std::to_string(i + 1) + " " + failures[i]);
  r.print_poses = std::move(poses);
  for (int fixes : repairs) r.cut.rounding_repairs += fixes;
  // The print poses on as few build plates as hold them (parts.3mf).
  {
    std::vector<Box3> boxes;
    for (const PrintPose& pose : r.print_poses) boxes.push_back(bounding_box(pose.mesh.vertices));
    r.plates = arrange_plates(boxes, options.build_volume_mm);
    // As parts.3mf can hold them (six significant digits): a part moves by at most 0.005 mm
    // on plates beyond 1000 mm, far less than the gap between parts.
    for (PlatePlacement& placed : r.plates.parts)
      for (int a = 0; a < 3; ++a) placed.offset[a] = io::three_mf_translation(placed.offset[a]);
  }
  return Ok{};
}

bool fits_build_volume_whole(const Vec3& size, const std::array<double, 3>& build_volume_mm) {
  if (!(build_volume_mm[0] > 0)) return false;
  MaterialBox box;
  box.add(Vec3{0, 0, 0});
  box.add(size);
  return fits_build_volume(box, build_volume_mm, 0);  // sorted sides against sorted limits
}

Status make_whole_part(PipelineResult& r, const TriMesh& model, const PipelineOptions& options) {
  // The checked model is the one part, rounded to float32 as its STL will hold it (and
  // repaired locally where the rounding folds it). Its layout has one part and no cells.
  CutPart part;
  part.mesh = round_to_float(model);
  int repairs = 0;
  if (const std::string defect = settle_rounded_mesh(part.mesh, repairs); !defect.empty())
    return make_error(ErrorCode::GeometryFailure, "the model as one part: " + defect);
  if (const std::string defect = part_mesh_defect(part.mesh); !defect.empty())
    return make_error(ErrorCode::GeometryFailure, "the model as one part: " + defect);
  part.volume_mm3 = signed_volume(part.mesh);
  part.bbox = bounding_box(part.mesh.vertices);
  part.method = "none";
  r.whole = true;
  r.cut = CutReport{};
  r.cut.rounding_repairs = repairs;
  r.cut.model_volume_mm3 = r.cut.parts_volume_mm3 = part.volume_mm3;
  r.cut.parts.push_back(std::move(part));
  r.parts = ExtractResult{};
  r.parts.layout.part_count = 1;
  r.parts.layout.directions = {-1};
  r.initial_layout = r.parts.layout;
  r.has_parts = true;
  if (Status st = place_parts_for_print(r, options); !st) return st;
  r.has_geometry = true;
  return Ok{};
}

}  // namespace interlock
