// Google Benchmark: the verifier on about 2,000 voxels, and extraction on voxel cubes and on
// the paper's Table 1 models' internal volumes.
#include <benchmark/benchmark.h>

#include <iterator>
#include <string>

#include "interlock/extract_parts.h"
#include "interlock/pipeline.h"
#include "interlock/verify_interlocking.h"
#include "paper_models.h"
#include "stages/gather_base.h"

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

// The look-ahead's window covers (extractor window_cover) on a ball of voxels in a grid of
// side N, boxes of 0.55 N voxels (a ball into octant-sized boxes): ns per grid cell is the
// clock's charge for them.
std::vector<uint8_t> ball(int n) {
  std::vector<uint8_t> m(size_t(n) * n * n, 0);
  const double c = 0.5 * n, r2 = 0.25 * n * n;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        m[size_t((z * n + y) * n + x)] = (x + 0.5 - c) * (x + 0.5 - c) + (y + 0.5 - c) * (y + 0.5 - c) + (z + 0.5 - c) * (z + 0.5 - c) <= r2;
  return m;
}
std::vector<MaterialBox> unit_boxes(int n) {
  std::vector<MaterialBox> b(size_t(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        MaterialBox& m = b[size_t((z * n + y) * n + x)];
        m.add(Vec3{double(x), double(y), double(z)});
        m.add(Vec3{x + 1.0, y + 1.0, z + 1.0});
      }
  return b;
}
void BM_WindowCover(benchmark::State& state) {
  const int n = int(state.range(0));
  const bool slabs = state.range(1) != 0;
  const std::vector<uint8_t> mask = ball(n);
  const std::vector<MaterialBox> boxes = unit_boxes(n);
  const double w = 0.55 * n;
  int cover = 0;
  for (auto _ : state) {
    cover = slabs ? detail::guillotine_window_cover({n, n, n}, mask, boxes, {w, w, w}, 1e-3)
                  : detail::greedy_window_cover({n, n, n}, mask, boxes, {w, w, w}, 1e-3, 20);
    benchmark::DoNotOptimize(cover);
  }
  state.counters["windows"] = cover;
  state.counters["ns_per_cell"] =
      benchmark::Counter(double(n) * n * n * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WindowCover)->ArgsProduct({{12, 18, 24}, {0, 1}})->Unit(benchmark::kMicrosecond);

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
