// Google Benchmark: the verifier on about 2,000 voxels, and extraction on voxel cubes and on
// the paper's Table 1 models' internal volumes.
#include <benchmark/benchmark.h>

#include <iterator>
#include <string>

#include "interlock/extract_parts.h"
#include "interlock/pipeline.h"
#include "interlock/verify_interlocking.h"
#include "paper_models.h"

namespace {

using namespace interlock;

std::vector<uint8_t> cube(int side) { return std::vector<uint8_t>(size_t(side) * side * side, 1); }

void BM_Verify(benchmark::State& state) {
  // 13^3 = 2,197 voxels in 10 verified parts.
  ExtractOptions o;
  o.parts = 10;
  auto r = extract_parts({13, 13, 13}, cube(13), o);
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    VerifyReport report = verify_interlocking(r.value().layout, {});
    benchmark::DoNotOptimize(report.ok);
  }
}
BENCHMARK(BM_Verify)->Unit(benchmark::kMillisecond);

void BM_ExtractCube(benchmark::State& state) {
  const int side = int(state.range(0)), parts = int(state.range(1));
  for (auto _ : state) {
    ExtractOptions o;
    o.parts = parts;
    o.time_limit_s = 60;
    auto r = extract_parts({side, side, side}, cube(side), o);
    if (!r) state.SkipWithError(r.error().message.c_str());
  }
}
BENCHMARK(BM_ExtractCube)->Args({6, 12})->Args({25, 10})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ExtractModel(benchmark::State& state, const bench::PaperModel* m, int parts) {
  const std::string dir = bench::models_dir();
  if (dir.empty()) {
    state.SkipWithError("../shared/data/models is absent");
    return;
  }
  PipelineOptions p;
  p.input = dir + "/" + m->file;
  p.grid.resolution = m->resolution;
  p.stop_before_extraction = true;
  auto run = run_pipeline(p);
  if (!run) {
    state.SkipWithError(run.error().message.c_str());
    return;
  }
  std::vector<uint8_t> internal(run.value().classes.roles.size());
  for (size_t c = 0; c < internal.size(); ++c) internal[c] = run.value().classes.roles[c] == CellRole::Internal;
  int ok = 0, tries = 0;
  for (auto _ : state) {
    ExtractOptions o;
    o.parts = parts;
    o.seed = uint64_t(++tries);
    ok += bool(extract_parts(run.value().grid.dims, internal, o));
  }
  state.counters["solved"] = double(ok) / double(tries);
}

}  // namespace

namespace interlock::bench {

/// Called from the registration in voxelize_bench.cpp (one place, no static-order games).
void register_extract_benchmarks() {
  const int parts[] = {6, 8, 10, 12, 16, 20};  // Table 1
  for (size_t i = 0; i < std::size(kPaperModels); ++i) {
    const PaperModel* m = &kPaperModels[i];
    const std::string name = std::string("ExtractModel/") + m->file + "/" + std::to_string(parts[i]) + "parts";
    benchmark::RegisterBenchmark(name.c_str(), BM_ExtractModel, m, parts[i])->Unit(benchmark::kMillisecond)->Iterations(3);
  }
}

}  // namespace interlock::bench
