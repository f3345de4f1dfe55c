// Google Benchmark: voxelization + local shape analysis + deformation per paper model.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "interlock/choose_grid.h"
#include "interlock/classify_voxels.h"
#include "interlock/deform_fragments.h"
#include "interlock/load_mesh.h"
#include "interlock/pipeline.h"
#include "paper_models.h"

namespace interlock {
void detail_assert_fail(const char* file, int line, const char* cond, const char* msg) {
  std::fprintf(stderr, "internal error: %s:%d: %s: %s\n", file, line, cond, msg);
  std::abort();
}
}  // namespace interlock

namespace {

using namespace interlock;

void BM_VoxelizeAndDeform(benchmark::State& state, const bench::PaperModel* model) {
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    state.SkipWithError("../shared/data/models is absent");
    return;
  }
  auto loaded = load_mesh(dir + "/" + model->file, {});
  if (!loaded) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  GridOptions grid_options;
  grid_options.resolution = model->resolution;
  for (auto _ : state) {
    auto grid = choose_grid(loaded.value().mesh, grid_options);
    auto deformed = deform_fragments(loaded.value().mesh, std::move(grid.value().grid), {}, grid_options.sample);
    VoxelClasses classes = classify_voxels(deformed.value().grid, {});
    benchmark::DoNotOptimize(classes.internal);
    state.counters["remesh_s"] = deformed.value().report.seconds_remesh;
    state.counters["deform_s"] = deformed.value().report.seconds_deform;
    state.counters["check_s"] = deformed.value().report.seconds_check;
  }
  state.counters["peak_rss_MiB"] = double(peak_rss_kib()) / 1024.0;
}

int register_all() {
  for (const bench::PaperModel& m : bench::kPaperModels)
    benchmark::RegisterBenchmark((std::string("VoxelizeAndDeform/") + m.file).c_str(), BM_VoxelizeAndDeform, &m)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
