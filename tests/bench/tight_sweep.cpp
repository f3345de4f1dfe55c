// tight_sweep.cpp — the part search in a tight build volume: for each part count, how many
// seeds give a layout (extraction + attachment, make_parts) within the time limit.
// Usage: interlock_tight_sweep MODEL LONGEST_MM VOLUME_MM RESOLUTION TIME_S SEEDS PARTS...
// With SWEEP_FULL=1 in the environment: the whole first error, and per boundary voxel left
// unattached its neighbours (part, role) and the box each neighbouring part would have with it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "interlock/pipeline.h"
#include "interlock/timer.h"

using namespace interlock;

int main(int argc, char** argv) {
  if (argc < 8) {
    std::fprintf(stderr, "usage: %s MODEL LONGEST_MM VOLUME_MM RESOLUTION TIME_S SEEDS PARTS...\n", argv[0]);
    return 1;
  }
  PipelineOptions p;
  p.input = argv[1];
  p.load.fit_longest_mm = std::atof(argv[2]);
  const double v = std::atof(argv[3]);
  p.build_volume_mm = {v, v, v};
  p.grid.resolution = std::atoi(argv[4]);
  const double limit = std::atof(argv[5]);
  const int seeds = std::atoi(argv[6]);
  p.stop_before_extraction = true;
  auto run = run_pipeline(p);
  if (!run) {
    std::printf("%s: %s\n", argv[1], run.error().message.c_str());
    return 1;
  }
  for (int a = 7; a < argc; ++a) {
    const int parts = std::atoi(argv[a]);
    int ok = 0;
    std::vector<double> times;
    std::string first_error;
    for (int s = 1; s <= seeds; ++s) {
      PipelineResult r = run.value();
      PipelineOptions o = p;
      o.stop_before_extraction = false;
      o.extraction.parts = parts;
      o.extraction.time_limit_s = limit;
      o.grid.seed = uint64_t(s);
      Stopwatch w;
      Status st = make_parts(r, o);
      times.push_back(w.seconds());
      if (st) ++ok;
      else if (first_error.empty()) first_error = st.error().message.substr(0, std::getenv("SWEEP_FULL") ? std::string::npos : 90);
      if (!st && std::getenv("SWEEP_FULL") && r.has_parts) {
        const PartLayout& l = r.parts.layout;
        std::printf("  internal voxels %lld, outside the largest component %lld, boundary %lld, unattached %zu\n",
                    (long long)r.classes.internal, (long long)r.parts.excluded_cells, (long long)r.classes.boundary,
                    r.attach.unattached.size());
        for (CellIndex u : r.attach.unattached) {
          const auto q = r.grid.cell_coords(u);
          const MaterialBox& mv = r.material[size_t(u)];
          std::printf("  left (%d,%d,%d) material %.0fx%.0fx%.0f:", q[0], q[1], q[2], mv.hi.x - mv.lo.x, mv.hi.y - mv.lo.y, mv.hi.z - mv.lo.z);
          for (int e = 0; e < 6; ++e) {
            const CellIndex n = l.neighbour(u, e);
            if (n < 0) continue;
            const PartId k = l.labels[size_t(n)];
            MaterialBox b = mv;
            for (size_t c = 0; c < l.labels.size(); ++c)
              if (l.labels[c] == k && k != 0) b.add(r.material[c]);
            std::printf(" [e%d part %d role %d -> %.0fx%.0fx%.0f]", e, int(k), int(r.classes.roles[size_t(n)]), b.hi.x - b.lo.x,
                        b.hi.y - b.lo.y, b.hi.z - b.lo.z);
          }
          std::printf("\n");
        }
      }
    }
    std::sort(times.begin(), times.end());
    std::printf("%s %g mm into %g mm, resolution %d, %2d parts: %d/%d in %g s, median %.2f s %s\n", argv[1],
                p.load.fit_longest_mm, v, p.grid.resolution, parts, ok, seeds, limit, times[times.size() / 2],
                first_error.c_str());
    std::fflush(stdout);
  }
}
