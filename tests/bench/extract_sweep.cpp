// extract_sweep.cpp — extraction over many seeds on the paper's Table 1 internal volumes
// and on voxel cubes: success rate, median and worst time, at a chosen group size.
// Usage: interlock_extract_sweep [seeds=20] [group_size=3] [model filter | cube]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "interlock/extract_parts.h"
#include "interlock/pipeline.h"
#include "interlock/timer.h"
#include "paper_models.h"

using namespace interlock;

namespace {

void sweep(const char* name, const std::array<int, 3>& dims, const std::vector<uint8_t>& internal, int parts,
           int seeds, int group) {
  std::vector<double> times;
  int ok = 0;
  double worst = 0, spread = 0;
  int moves = 0;
  std::string first_error;
  for (int s = 1; s <= seeds; ++s) {
    ExtractOptions o;
    o.parts = parts;
    o.group_size = group;
    o.seed = uint64_t(s);
    Stopwatch w;
    auto r = extract_parts(dims, internal, o);
    const double t = w.seconds();
    times.push_back(t);
    worst = std::max(worst, t);
    if (r) {
      ++ok;
      std::vector<int> size(size_t(parts) + 1, 0);
      for (auto l : r.value().layout.labels) ++size[size_t(l)];
      const int lo = *std::min_element(size.begin() + 1, size.end()), hi = *std::max_element(size.begin() + 1, size.end());
      spread = std::max(spread, double(hi) / double(lo));
      moves += r.value().balance_moves;
    }
    else if (first_error.empty()) first_error = r.error().message;
  }
  std::sort(times.begin(), times.end());
  const int64_t n = std::count(internal.begin(), internal.end(), uint8_t(1));
  std::printf("%-16s %5lld voxels %3d parts K=%d: %2d/%2d solved, median %8.3f s, worst %8.3f s, size ratio %.2f (%d moves) %s\n",
              name, (long long)n, parts, group, ok, seeds, times[times.size() / 2], worst, spread, moves, first_error.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const int group = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::string filter = argc > 3 ? argv[3] : "";
  const int parts[] = {6, 8, 10, 12, 16, 20};  // Table 1
  const std::string dir = bench::models_dir();
  for (size_t i = 0; i < std::size(bench::kPaperModels) && !dir.empty(); ++i) {
    const auto& m = bench::kPaperModels[i];
    if (!filter.empty() && std::string(m.file).find(filter) == std::string::npos) continue;
    PipelineOptions p;
    p.input = dir + "/" + m.file;
    p.grid.resolution = m.resolution;
    p.stop_before_extraction = true;
    auto run = run_pipeline(p);
    if (!run) {
      std::printf("%s: %s\n", m.name, run.error().message.c_str());
      continue;
    }
    std::vector<uint8_t> internal(run.value().classes.roles.size());
    for (size_t c = 0; c < internal.size(); ++c) internal[c] = run.value().classes.roles[c] == CellRole::Internal;
    sweep(m.name, run.value().grid.dims, internal, parts[i], seeds, group);
  }
  if (filter.empty() || filter == "cube") {
    sweep("cube 4^3", {4, 4, 4}, std::vector<uint8_t>(64, 1), 8, seeds, group);
    sweep("cube 5^3", {5, 5, 5}, std::vector<uint8_t>(125, 1), 10, seeds, group);
    sweep("cube 6^3", {6, 6, 6}, std::vector<uint8_t>(216, 1), 12, seeds, group);
    sweep("cube 6^3", {6, 6, 6}, std::vector<uint8_t>(216, 1), 20, seeds, group);
    sweep("cube 25^3", {25, 25, 25}, std::vector<uint8_t>(15625, 1), 10, std::min(seeds, 3), group);
  }
  if (dir.empty()) std::printf("../shared/data/models is absent: models skipped\n");
}
