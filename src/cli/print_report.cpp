#include "cli/print_report.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "interlock/assembly_steps.h"

namespace interlock::cli {
namespace {

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void print_voxel_stages(std::ostream& out, const PipelineResult& r);
void print_parts(std::ostream& out, const PipelineResult& r);

}  // namespace

void print_mesh_report(std::ostream& out, const MeshReport& r) {
  out << "input        " << r.path << (r.format.empty() ? "" : " (" + r.format + ")") << "\n";
  if (r.file_triangles > 0) {
    out << "vertices     " << r.vertices << "  (" << r.file_vertices << " in file";
    if (r.welded_vertices) out << ", " << r.welded_vertices << " welded";
    if (r.unreferenced_vertices) out << ", " << r.unreferenced_vertices << " unused";
    out << ")\n";
    out << "faces        " << r.triangles;
    if (r.triangles != r.input_triangles) out << "  (" << r.input_triangles << " before repair)";
    out << "\n";
    out << "components   " << r.components << "\n";
    if (r.solids.size() > 1)
      out << "solids       " << r.solids.size() << " separate (components that enclose material; the rest are cavities)\n";
    out << "genus        " << (r.genus < 0 ? std::string("n/a (not a closed manifold)") : std::to_string(r.genus)) << "\n";
    out << "volume       " << fixed(r.volume_mm3) << " mm^3\n";
    const Vec3 s = r.bbox_mm.size();
    out << "bounding box " << fixed(s.x) << " x " << fixed(s.y) << " x " << fixed(s.z) << " mm  from ("
        << fixed(r.bbox_mm.min.x) << ", " << fixed(r.bbox_mm.min.y) << ", " << fixed(r.bbox_mm.min.z)
        << ") to (" << fixed(r.bbox_mm.max.x) << ", " << fixed(r.bbox_mm.max.y) << ", "
        << fixed(r.bbox_mm.max.z) << ")\n";
  }
  out << "verdict      " << r.verdict << "\n";
}

void print_pipeline_summary(std::ostream& out, const PipelineResult& r) {
  const MeshReport& in = r.input;
  const Vec3 s = in.bbox_mm.size();
  out << "input        " << in.path << " (" << in.format << "): " << in.vertices << " vertices, " << in.triangles
      << " faces, " << fixed(in.volume_mm3) << " mm^3, " << fixed(s.x) << " x " << fixed(s.y) << " x " << fixed(s.z)
      << " mm" << (in.verdict == "ok" ? "" : ", " + in.verdict) << "\n";
  if (!r.whole) print_voxel_stages(out, r);
  print_parts(out, r);
}

namespace {
void print_voxel_stages(std::ostream& out, const PipelineResult& r) {
  out << "grid         " << r.grid.dims[0] << " x " << r.grid.dims[1] << " x " << r.grid.dims[2] << " voxels of "
      << fixed(r.grid.voxel_size, 4) << " mm, " << r.grid.subsamples_per_axis << " subsamples per edge (trial "
      << r.chosen_trial + 1 << " of " << r.grid_trials << ")\n";
  const VoxelCounts& b = r.before_deformation;
  out << "voxelized    " << b.total << " voxels: " << b.full << " full, " << b.partial << " partial, " << b.tiny
      << " tiny, " << b.disconnected << " disconnected\n";
  const DeformReport& d = r.deformation;
  out << "deformed     " << d.fragments_moved << " fragments in " << d.iterations << " steps over " << d.rounds
      << " rounds; max displacement " << fixed(d.max_displacement_mm, 4) << " mm (" << fixed(d.max_displacement_voxels)
      << " voxel); " << d.faces_remeshed << " faces remeshed"
      << (d.remesh == RemeshMethod::Split ? " (long edges split: isotropic remeshing folded the surface)" : "");
  if (d.folds_remeshed) out << " (remeshed again where it folded: " << d.folds_remeshed << "x)";
  out << "\n";
  const VoxelCounts& a = r.after_deformation;
  out << "voxels       " << a.total << " voxels: " << a.full << " full, " << a.internal << " internal";
  if (a.bridges) out << " (" << a.bridges << " of them bridges between internal regions)";
  out << ", " << a.boundary << " boundary; " << a.tiny << " tiny, " << a.disconnected << " disconnected\n";
  out << "shape graph  " << r.shape_edges[3] << " strong, " << r.shape_edges[2] << " normal, " << r.shape_edges[1]
      << " weak, " << r.shape_edges[0] << " none\n";
  out << "saliency     eps " << fixed(r.saliency.epsilon_mm, 4) << " mm on " << r.saliency.evaluated_vertices
      << " vertices; " << r.saliency_edges << " boundary voxel pairs, " << r.strong_saliency_edges << " strongly salient\n";
}

}  // namespace

/// "N boundary voxels attached in P passes" (of Algorithm 1). Before those passes, voxels
/// in a part's way out join that part (the forced pass) and, after the reach round, voxels
/// join the part it sized for them; when that placed every one, no pass ran, and the
/// phrase says where they went instead of "in 0 passes".
std::string attached_phrase(const AttachReport& a) {
  if (a.attached == 0 && a.passes == 0 && a.unattached.empty()) return "no boundary voxels to attach";
  const std::string n = std::to_string(a.attached) + (a.attached == 1 ? " boundary voxel attached" : " boundary voxels attached");
  if (a.passes > 0) return n + " in " + std::to_string(a.passes) + (a.passes == 1 ? " pass" : " passes");
  std::string how;
  if (a.by_owner > 0)
    how = std::to_string(a.by_owner) + (a.by_owner == 1 ? " to the part planned for it" : " to the parts planned for them");
  if (a.forced > 0)
    how += (how.empty() ? "" : ", ") + std::to_string(a.forced) +
           (a.forced == 1 ? " to the part whose way out it lies in" : " to the parts whose way out they lie in");
  return n + " before any pass of Algorithm 1" + (how.empty() ? std::string() : " (" + how + ")");
}

namespace {

void print_parts(std::ostream& out, const PipelineResult& r) {
  const BuildVolumeSource& bv = r.build_volume_source;
  if (r.build_volume_mm[0] > 0) {
    out << "build volume " << fixed(r.build_volume_mm[0], 1) << " x " << fixed(r.build_volume_mm[1], 1) << " x "
        << fixed(r.build_volume_mm[2], 1) << " mm per part";
    if (!bv.printer.empty())
      out << " (" << (bv.printer == "default" ? "the default, no --printer given: " : bv.printer == "custom" ? "--build-volume " : bv.printer + ": ")
          << fixed(bv.printer_mm[0], 0) << " x " << fixed(bv.printer_mm[1], 0) << " x " << fixed(bv.printer_mm[2], 0)
          << " mm less a " << fixed(bv.margin_mm, 1) << " mm margin on each side)";
    out << "\n";
  } else {
    out << "build volume none (no limit on the part size)\n";
  }
  if (r.whole) {
    out << "part count   automatic: 1 (the model fits the build volume as it is; --parts N splits it anyway)\n";
  } else if (!r.counts_tried.empty()) {
    out << "part count   automatic:";
    for (size_t i = 0; i < r.counts_tried.size(); ++i) {
      const auto& t = r.counts_tried[i];
      if (i == 0 || t.resolution != r.counts_tried[i - 1].resolution) out << (i ? ";" : "") << " resolution " << t.resolution << ":";
      out << " " << t.parts << (t.outcome == "ok" ? " (ok" : " (no") << (t.again ? ", again)" : ")");
    }
    if (r.cells_apart > 2) out << "; at least " << r.cells_apart << " (voxels no part can hold two of)";
    out << "\n";
  }
  if (r.has_parts && r.whole) {
    out << "parts        1 part, the model whole: nothing interlocks, no voxels, no CSG\n";
  } else if (r.has_parts) {
    const PartLayout& layout = r.parts.layout;
    std::vector<int64_t> size(size_t(layout.part_count) + 1, 0);
    for (PartId l : layout.labels) ++size[size_t(l)];
    out << "parts        " << layout.part_count << " interlocking parts (" << (r.verification.ok ? "verified" : "NOT verified")
        << "), largest/smallest " << fixed(size_ratio(layout)) << "; " << attached_phrase(r.attach)
        << (r.attach.room_made > 0 ? " (" + std::to_string(r.attach.room_made) + " where a neighbouring part made room)" : std::string())
        << (r.attach.unblocked > 0 ? " (" + std::to_string(r.attach.unblocked) + " after voxels in their way moved)" : std::string())
        << (r.attach_tries > 1 ? " (parts made " + std::to_string(r.attach_tries) + " times)" : std::string()) << "\n";
    out << "seams        saliency score " << fixed(r.seams.score_before) << " -> " << fixed(r.seams.score_after) << " ("
        << r.seams.moves << " voxels moved)\n";
    out << "disassembly ";
    for (int k = 1; k <= layout.part_count; ++k) {
      const int dir = layout.directions[size_t(k - 1)];
      out << " " << k << (dir >= 0 ? direction_name(dir) : "") << " (" << size[size_t(k)] << ")";
    }
    out << "\n";
  }
  if (r.has_geometry) {
    const CutReport& c = r.cut;
    const double loss = c.model_volume_mm3 - c.parts_volume_mm3;
    if (!r.whole)
      out << "geometry     model " << fixed(c.model_volume_mm3) << " mm^3, parts " << fixed(c.parts_volume_mm3)
        << " mm^3 (clearance takes " << fixed(loss) << " mm^3, " << fixed(100 * loss / c.model_volume_mm3) << "%); "
        << r.mating_faces << " mating voxel faces\n";
    for (int k = 1; k <= r.parts.layout.part_count; ++k) {
      const CutPart& p = c.parts[size_t(k - 1)];
      const Vec3 box = p.bbox.size();
      const int dir = r.parts.layout.directions[size_t(k - 1)];
      out << "  " << r.part_files[size_t(k - 1)] << "  " << fixed(p.volume_mm3, 1) << " mm^3, " << fixed(box.x, 1) << " x "
          << fixed(box.y, 1) << " x " << fixed(box.z, 1) << " mm, " << p.mesh.triangles.size() << " triangles, "
          << (r.whole ? std::string("the whole model")
              : dir >= 0 ? std::string("removed along ") + direction_name(dir) : std::string("the base, stays last"))
          << " (" << p.method << ")\n";
    }
    out << "assembly    ";
    int step = 0;
    for (const AssemblyStep& st : assembly_steps(r.parts.layout, r.part_files))
    {
      out << (step == 0 ? " " : "             ");
      out << ++step << ". " << st.text << "\n";
    }
    if (r.written)
      out << "written      " << r.part_files.size() << (r.part_files.size() == 1 ? " part" : " parts")
          << " (part_NN.stl assembled, print/part_NN.stl turned for printing), parts.3mf, assembly.glb, preview.png"
          << " and assembly.json in " << r.output_dir << "\n";
    else out << "written      nothing (no -o DIR given)\n";
  }
  out << "time        ";
  // A stage run more than once (the automatic count's bisection) is summed, in the order
  // of its first run, as in the JSON report.
  std::vector<StageTime> stages;
  double total = 0;
  for (const StageTime& t : r.timings) {
    auto same = std::find_if(stages.begin(), stages.end(), [&](const StageTime& s) { return s.stage == t.stage; });
    if (same == stages.end()) stages.push_back(t);
    else same->seconds += t.seconds;
    total += t.seconds;
  }
  for (const StageTime& t : stages) out << " " << t.stage << " " << fixed(t.seconds) << " s,";
  out << " total " << fixed(total) << " s; peak memory " << r.peak_rss_kib / 1024 << " MiB\n";
}

}  // namespace
}  // namespace interlock::cli
