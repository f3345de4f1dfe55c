// table2 — the paper's Table 2 columns for its models, ours beside the paper's, plus the
// deformation's displacement, the deviation both ways, and the time of voxelization + analysis + deformation.
// Usage: interlock_table2 [--seed N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cgal/surface_ops.h"
#include "interlock/pipeline.h"
#include "paper_models.h"

int main(int argc, char** argv) {
  using namespace interlock;
  uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    std::fprintf(stderr, "table2: ../shared/data/models is absent\n");
    return 2;
  }
  std::printf("| model | grid ours / paper | disconnected before | tiny before | total before | full | internal | "
              "boundary | total after | tiny, disconnected after | max displacement (voxel) | max deviation (voxel) | voxelize + deform (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for (const bench::PaperModel& m : bench::kPaperModels) {
    PipelineOptions o;
    o.input = dir + "/" + m.file;
    o.grid.resolution = m.resolution;
    o.stop_before_extraction = true;
    o.grid.seed = seed;
    auto r = run_pipeline(o);
    if (!r) {
      std::printf("| %s | error: %s |\n", m.name, r.error().message.c_str());
      ++failures;
      continue;
    }
    const PipelineResult& p = r.value();
    const VoxelCounts &b = p.before_deformation, &a = p.after_deformation;
    // The displacement is the farthest deformed vertex from the input surface; the input's
    // own vertices can lie farther from the result (remeshing to chords of h/4 flattens
    // detail, a pushed-in tip leaves its input vertex behind): the deviation is the farther
    // of the two, measured here, outside the timed run.
    const double deviation = std::max(cgal::max_distance_to_surface(p.input_mesh, p.model.vertices),
                                      cgal::max_distance_to_surface(p.model, p.input_mesh.vertices));
    double seconds = 0;
    for (const StageTime& t : p.timings)
      if (t.stage == "voxelize" || t.stage == "deform" || t.stage == "classify") seconds += t.seconds;
    std::printf("| %s | %dx%dx%d / %s | %lld / %d | %lld / %d | %lld / %d | %lld / %d | %lld / %d | %lld / %d | "
                "%lld / %d | %lld, %lld | %.3f | %.3f | %.2f |\n",
                m.name, p.grid.dims[0], p.grid.dims[1], p.grid.dims[2], m.grid, (long long)b.disconnected,
                m.disconnected, (long long)b.tiny, m.tiny, (long long)b.total, m.total_before, (long long)a.full,
                m.full, (long long)a.internal, m.internal, (long long)a.boundary, m.boundary, (long long)a.total,
                m.total_after, (long long)a.tiny, (long long)a.disconnected, p.deformation.max_displacement_voxels,
                deviation / p.grid.voxel_size, seconds);
    if (a.tiny || a.disconnected) ++failures;
  }
  return failures ? 1 : 0;
}
