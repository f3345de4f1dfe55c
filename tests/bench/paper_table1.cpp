// paper_table1.cpp — one row of the Table 1 comparison per call (one process per model, so
// the peak RSS is the model's own): the paper's grid and part count, the model scaled to
// 200 mm, a cube build volume of the paper's length ratio x 200 mm (the largest part must
// fit, as in the paper), SEEDS seeds; per-stage median wall time, total, peak RSS, our
// length ratio (longest part side / longest model side), verification, and the paper's
// time and ratio beside ours. With --nef, the CSG stage is run again with Nef on the same
// parts and the Nef / corefinement time ratio printed. "other/csg": per seed, every stage
// but the CSG over the CSG (issue 8 asks for below 1), the median over the seeds.
// With --search, only the part search's counted seconds per seed (search_clock.h: the same
// on every machine), summed over the seeds that found parts: the measure to compare changes
// to the search by, free of the machine's noise.
// With --per-seed, one line per seed instead of the row: the round whose set of parts was
// kept, the counted search seconds, the stages that decide the row (deformation, search,
// CSG), the other stages over the CSG and the total: where a row's medians come from (a
// model whose first sets attach at once beside one that needs the reach round).
// With --volume R, the cube's side is R x 200 mm instead of the paper's length ratio (the
// row's name says so): a looser volume trades length ratio for search time, which issue 8
// allows on two of the six models.
//   interlock_paper_table1 INDEX [SEEDS] [--nef | --search | --per-seed] [--volume R]
//   (INDEX 0..5; --header for the header)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "interlock/cut_parts.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "interlock/search_clock.h"
#include "interlock/timer.h"
#include "paper_models.h"

using namespace interlock;

namespace {

struct PaperRow {
  int parts;
  double seconds;       // Table 1, 3.4 GHz desktop
  double length_ratio;  // max part length / max model length
};
constexpr PaperRow kPaper[] = {{6, 25, 0.665}, {8, 42, 0.635}, {10, 62, 0.615},
                               {12, 43, 0.755}, {16, 32, 0.445}, {20, 150, 0.580}};
const char* kStages[] = {"load", "voxelize", "deform", "saliency", "extract+attach", "seams", "clearance", "csg"};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--header") == 0) {
    std::printf("%-13s %5s %6s", "model", "parts", "bv mm");
    for (const char* s : kStages) std::printf(" %8.8s", s);
    std::printf(" %7s %6s %7s %7s %6s %8s %7s %9s %6s\n", "total s", "MiB", "ok", "ratio", "paper", "paper s", "speedup",
                "other/csg", "nef x");
    return 0;
  }
  const int index = argc > 1 ? std::atoi(argv[1]) : 0;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  bool nef = false, search = false, per_seed_lines = false;
  double volume_ratio = 0;  // 0: the paper's length ratio
  for (int i = 3; i < argc; ++i) {
    if (std::strcmp(argv[i], "--nef") == 0) nef = true;
    if (std::strcmp(argv[i], "--search") == 0) search = true;
    if (std::strcmp(argv[i], "--per-seed") == 0) per_seed_lines = true;
    if (std::strcmp(argv[i], "--volume") == 0 && i + 1 < argc) volume_ratio = std::atof(argv[++i]);
  }
  const std::string dir = bench::models_dir();
  if (dir.empty() || index < 0 || index > 5) {
    std::printf("../shared/data/models is absent or the index is not 0..5\n");
    return 0;
  }
  const bench::PaperModel& m = bench::kPaperModels[index];
  const PaperRow& paper = kPaper[index];
  PipelineOptions p;
  p.input = dir + "/" + m.file;
  const Vec3 size = check_mesh_file(p.input, LoadOptions{}).report.bbox_mm.size();
  p.load.scale = 200.0 / std::max({size.x, size.y, size.z});
  p.grid.resolution = m.resolution;
  p.extraction.parts = paper.parts;
  const double limit = 200.0 * (volume_ratio > 0 ? volume_ratio : paper.length_ratio);
  std::string name = m.name;
  if (volume_ratio > 0) name += " @" + std::to_string(int(std::lround(100 * volume_ratio))) + "%";
  p.build_volume_mm = {limit, limit, limit};
  std::map<std::string, std::vector<double>> stage;
  std::vector<double> total, ratio, other_over_csg;
  int ok = 0;
  double nef_ratio = 0;
  // --search: the part search's counted seconds per seed (search_clock.h), failures too.
  std::vector<double> counted;
  std::string per_seed;
  for (int seed = 1; seed <= seeds; ++seed) {
    p.grid.seed = uint64_t(seed);
    SearchClock clock;  // from 0, as run_pipeline's own
    if (search) p.extraction.clock = &clock;
    auto r = run_pipeline(p);
    p.extraction.clock = nullptr;
    const bool found = r && r.value().verification.ok;
    if (search) {
      char cell[32];
      std::snprintf(cell, sizeof cell, " %.2f%s", clock.seconds(), found ? "" : "!");
      per_seed += cell;
      if (found) counted.push_back(clock.seconds());
      continue;
    }
    if (!found) {
      if (per_seed_lines) std::printf("%-13s seed %2d  no parts: %s\n", name.c_str(), seed, r ? "not verified" : r.error().message.c_str());
      continue;
    }
    ++ok;
    double sum = 0, csg = 0;
    std::map<std::string, double> of_seed;
    for (const StageTime& t : r.value().timings) {
      stage[t.stage].push_back(t.seconds);
      of_seed[t.stage] += t.seconds;
      sum += t.seconds;
      if (t.stage == "csg") csg += t.seconds;
    }
    if (per_seed_lines) {
      const PipelineResult::SearchRound round = r.value().search_round;
      std::printf("%-13s seed %2d  %-10s counted %6.2f s  deform %6.3f  extract+attach %6.3f  csg %6.3f  other/csg %5.2f  total %6.3f\n",
                  name.c_str(), seed,
                  round == PipelineResult::SearchRound::FirstSet ? "first sets"
                  : round == PipelineResult::SearchRound::Reach  ? "reach"
                                                                 : "margin",
                  r.value().search_counted_s, of_seed["deform"], of_seed["extract+attach"], csg,
                  csg > 0 ? (sum - csg) / csg : 0.0, sum);
      continue;
    }
    total.push_back(sum);
    if (csg > 0) other_over_csg.push_back((sum - csg) / csg);
    double longest = 0;
    for (const CutPart& part : r.value().cut.parts) {
      const Vec3 s = part.bbox.size();
      longest = std::max({longest, s.x, s.y, s.z});
    }
    ratio.push_back(longest / 200.0);
    if (nef && seed == 1) {
      auto solids = build_part_solids(r.value().grid, r.value().parts.layout, p.solids);
      Stopwatch watch;
      // The crumbs the pipeline drops (a cut in one piece and crumbs below this) are dropped
      // here too, or a layout whose cut left one fails both cuts and prints no ratio.
      const double crumb = crumb_volume_mm3(r.value().grid.voxel_size);
      auto core = cut_parts(r.value().model, solids.value(), CsgMethod::Epick, crumb);
      const double t_core = watch.lap();
      auto exact = cut_parts(r.value().model, solids.value(), CsgMethod::Nef, crumb);
      const double t_nef = watch.lap();
      if (core && exact) nef_ratio = t_nef / t_core;
      for (const auto* cut : {&core, &exact})
        if (!*cut) std::fprintf(stderr, "%s: the Nef comparison's cut failed: %s\n", m.name, cut->error().message.c_str());
    }
  }
  if (per_seed_lines) return 0;
  if (search) {
    double sum = 0;
    for (double c : counted) sum += c;
    std::printf("%-13s %d/%d found, counted search s summed %.1f, median %.2f; per seed (! none found):%s\n", name.c_str(),
                int(counted.size()), seeds, sum, median(counted), per_seed.c_str());
    return 0;
  }
  std::printf("%-13s %5d %6.0f", name.c_str(), paper.parts, limit);
  for (const char* s : kStages) std::printf(" %8.3f", median(stage[s]));
  const double t = median(total);
  std::printf(" %7.2f %6lld %4d/%-2d %6.1f%% %5.1f%% %8.0f %6.0fx", t, (long long)(peak_rss_kib() / 1024), ok, seeds,
              100 * median(ratio), 100 * paper.length_ratio, paper.seconds, t > 0 ? paper.seconds / t : 0.0);
  std::printf(" %9.2f", median(other_over_csg));
  if (nef) std::printf(" %6.1f", nef_ratio);
  std::printf("\n");
  return 0;
}
